// Elements: the unit every physical field lives on (DESIGN.md: patch x material). A patch is
// split into one or more elements; with material detail off (the thesis' default) each patch
// is exactly one element. Later issues add layouts (window maps) that split a patch by face
// (u, v); element_at is the one place that maps a point of a patch to its element.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "materials/material_catalog.h"
#include "mesh/mesh.h"

namespace urbanray::mesh {

struct Element {
  std::uint32_t id = 0;        // index into ElementTable::elements
  std::uint32_t patch_id = 0;  // the patch it is part of
  materials::MaterialId material;
  double area_fraction = 1.0;  // share of the patch's area
  double area_m2 = 0.0;        // area_fraction * patch area
};

struct ElementTable {
  std::vector<Element> elements;  // grouped by patch, patches in increasing id order
  // Elements of patch p are elements[first_element_of_patch[p], first_element_of_patch[p+1]).
  std::vector<std::uint32_t> first_element_of_patch;  // size patches + 1

  std::uint32_t element_count_of_patch(std::uint32_t patch_id) const {
    return first_element_of_patch[patch_id + 1] - first_element_of_patch[patch_id];
  }
  // The element of patch patch_id containing the face point face_uv (face coordinates, m).
  std::uint32_t element_at(std::uint32_t patch_id, Vec2 face_uv) const;
};

// Material detail off: each patch is one element with the patch's material and area.
ElementTable one_element_per_patch(const Mesh& mesh);

}  // namespace urbanray::mesh
