#include "rt/hit_mapping.h"

#include "core/check.h"

namespace urbanray::rt {

HitMapper::HitMapper(const mesh::Mesh& mesh) {
  // What every backend relies on, checked once here rather than per ray.
  UR_CHECK(mesh.primitive_patch.size() == mesh.primitives.size(), "every primitive has a patch");
  for (const auto& primitive : mesh.primitives) {
    for (const std::uint32_t vertex : primitive) {
      UR_CHECK(vertex < mesh.vertices.size(), "primitive vertices exist");
    }
  }
  targets_.reserve(mesh.primitives.size());
  for (const std::uint32_t patch_id : mesh.primitive_patch) {
    UR_CHECK(patch_id < mesh.patches.size(), "primitive patches exist");
    const std::uint32_t face_id = mesh.patches[patch_id].face_id;
    UR_CHECK(face_id < mesh.faces.size(), "patch faces exist");
    targets_.push_back({patch_id, face_id});
  }
  frames_.reserve(mesh.faces.size());
  for (const mesh::Face& face : mesh.faces) frames_.push_back(face.frame);
}

}  // namespace urbanray::rt
