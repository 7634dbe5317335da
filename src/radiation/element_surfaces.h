// What the radiation models read of each element's surface: its facing and its optical
// properties (from its material, materials/material_properties.h).
#pragma once

#include <vector>

#include "core/vec.h"
#include "mesh/element.h"
#include "mesh/mesh.h"

namespace urbanray::radiation {

struct ElementSurfaces {
  std::vector<Vec3> normal;    // unit, the front side of the element's face
  std::vector<double> albedo;  // shortwave reflectance, diffuse and specular together
  // The specular share of it, albedo * (1 - diffuse_fraction): mirror-like (glass).
  std::vector<double> specular_reflectance;
  // Shortwave passing through into the building (glazing): neither reflected nor absorbed.
  std::vector<double> transmittance;
  std::vector<double> emissivity;  // longwave; reflectance 1 - emissivity
  std::vector<double> area_m2;

  std::size_t size() const { return normal.size(); }
};

ElementSurfaces element_surfaces(const mesh::Mesh& mesh, const mesh::ElementTable& elements);

}  // namespace urbanray::radiation
