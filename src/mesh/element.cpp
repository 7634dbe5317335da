#include "mesh/element.h"

#include "core/check.h"

namespace urbanray::mesh {

std::uint32_t ElementTable::element_at(std::uint32_t patch_id, Vec2 face_uv) const {
  UR_CHECK(patch_id + 1 < first_element_of_patch.size(), "patch id within the element table");
  // Only the one-element-per-patch layout exists so far, so every point of the patch is in
  // its first element; layouts that split patches will look face_uv up here.
  static_cast<void>(face_uv);
  UR_CHECK(element_count_of_patch(patch_id) >= 1, "every patch has an element");
  return first_element_of_patch[patch_id];
}

ElementTable one_element_per_patch(const Mesh& mesh) {
  ElementTable table;
  table.elements.reserve(mesh.patches.size());
  table.first_element_of_patch.reserve(mesh.patches.size() + 1);
  for (const Patch& patch : mesh.patches) {
    table.first_element_of_patch.push_back(static_cast<std::uint32_t>(table.elements.size()));
    Element element;
    element.id = static_cast<std::uint32_t>(table.elements.size());
    element.patch_id = patch.id;
    element.material = patch.material;
    element.area_fraction = 1.0;
    element.area_m2 = patch.area_m2;
    table.elements.push_back(element);
  }
  table.first_element_of_patch.push_back(static_cast<std::uint32_t>(table.elements.size()));
  return table;
}

}  // namespace urbanray::mesh
