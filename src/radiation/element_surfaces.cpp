#include "radiation/element_surfaces.h"

#include "materials/material_properties.h"

namespace urbanray::radiation {

ElementSurfaces element_surfaces(const mesh::Mesh& mesh, const mesh::ElementTable& elements) {
  ElementSurfaces surfaces;
  const std::size_t n = elements.elements.size();
  surfaces.normal.reserve(n);
  surfaces.albedo.reserve(n);
  surfaces.specular_reflectance.reserve(n);
  surfaces.transmittance.reserve(n);
  surfaces.emissivity.reserve(n);
  surfaces.area_m2.reserve(n);
  for (const mesh::Element& element : elements.elements) {
    const materials::MaterialProperties& properties =
        materials::material_properties(element.material);
    surfaces.normal.push_back(mesh.patches[element.patch_id].normal);
    surfaces.albedo.push_back(properties.albedo);
    surfaces.specular_reflectance.push_back(properties.albedo *
                                            (1.0 - properties.diffuse_fraction));
    surfaces.transmittance.push_back(properties.transmittance);
    surfaces.emissivity.push_back(properties.emissivity);
    surfaces.area_m2.push_back(element.area_m2);
  }
  return surfaces;
}

}  // namespace urbanray::radiation
