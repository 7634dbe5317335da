// Elements: the unit every physical field lives on (docs/architecture.md: patch x material). A
// patch is split into one or more elements; with material detail off (the thesis' default) each
// patch is exactly one element of the face's base material. With material detail on (the thesis'
// -atex), a patch splits into one element per material its face layout (materials/
// face_layout.h: windows, window maps) puts on it, with area fractions sampled from the
// layout; element_at is the one place that maps a point of a patch to its element.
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
  // A face point inside the element (the layout sample nearest the element's sampled
  // centroid): where a sample point goes if the patch's stratified points all miss it.
  Vec2 inside_uv_m;
};

struct ElementTable {
  std::vector<Element> elements;  // grouped by patch, patches in increasing id order
  // Elements of patch p are elements[first_element_of_patch[p], first_element_of_patch[p+1]).
  std::vector<std::uint32_t> first_element_of_patch;  // size patches + 1

  std::uint32_t element_count_of_patch(std::uint32_t patch_id) const {
    return first_element_of_patch[patch_id + 1] - first_element_of_patch[patch_id];
  }
  // The mesh whose face layouts split patches; set by detailed_elements (null: every patch
  // is one element). It must outlive the table.
  const Mesh* mesh = nullptr;

  // The element of patch patch_id containing the face point face_uv (face coordinates, m):
  // the element of the material the face layout names there. A material the area sampling
  // did not see on the patch (a sliver finer than its grid) falls to the patch's largest
  // element.
  std::uint32_t element_at(std::uint32_t patch_id, Vec2 face_uv) const;
};

// Material detail off: each patch is one element with the patch's material and area.
ElementTable one_element_per_patch(const Mesh& mesh);

// Layout samples per side of a patch for the area fractions of detailed_elements: 32 x 32 =
// 1,024 points, so a fraction is good to ~1/1024 of the patch on straight window edges.
inline constexpr int kLayoutSamplesPerSide = 32;

// Material detail on: each patch splits into one element per material of its face's layout,
// found on an n x n grid of cell centres over the patch's cell (those inside the face
// outline); area fractions are the shares of those samples. Elements of a patch are in
// increasing material id. Patches of uniform faces are one element, as in
// one_element_per_patch.
ElementTable detailed_elements(const Mesh& mesh, int samples_per_side = kLayoutSamplesPerSide);

}  // namespace urbanray::mesh
