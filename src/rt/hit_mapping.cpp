#include "rt/hit_mapping.h"

#include "core/check.h"

namespace urbanray::rt {

HitMapper::HitMapper(const mesh::Mesh& mesh) {
  // What every backend relies on, checked once here rather than per ray.
  UR_CHECK_EQ(mesh.primitive_patch.size(), mesh.primitives.size(), "every primitive has a patch");
  for (const auto& primitive : mesh.primitives) {
    for (const std::uint32_t vertex : primitive) {
      UR_CHECK_LT(vertex, mesh.vertices.size(), "primitive vertices exist");
    }
  }
  targets_.reserve(mesh.primitives.size());
  for (const std::uint32_t patch_id : mesh.primitive_patch) {
    UR_CHECK_LT(patch_id, mesh.patches.size(), "primitive patches exist");
    const std::uint32_t face_id = mesh.patches[patch_id].face_id;
    UR_CHECK_LT(face_id, mesh.faces.size(), "patch faces exist");
    targets_.push_back({patch_id, face_id});
  }
  frames_.reserve(mesh.faces.size());
  for (const mesh::Face& face : mesh.faces) frames_.push_back(face.frame);
}

HitMapper::HitMapper(const mesh::Mesh& mesh, const mesh::MergedPrimitives& merged) {
  UR_CHECK(merged.primitive_target.size() == merged.primitives.size() &&
               merged.primitive_face.size() == merged.primitives.size(),
           "every merged primitive has a target and a face");
  for (const auto& primitive : merged.primitives) {
    for (const std::uint32_t vertex : primitive) {
      UR_CHECK_LT(vertex, merged.vertices.size(), "merged primitive vertices exist");
    }
  }
  for (const mesh::CellRectangle& rectangle : merged.rectangles) {
    UR_CHECK(rectangle.face_id < mesh.faces.size() && rectangle.columns > 0 && rectangle.rows > 0 &&
                 rectangle.first_row + rectangle.rows <= merged.first_patch_of_row.size(),
             "merged rectangles are on faces, with cells and rows");
    for (std::uint32_t r = 0; r < rectangle.rows; ++r) {
      const std::uint32_t last =
          merged.first_patch_of_row[rectangle.first_row + r] + rectangle.columns - 1;
      UR_CHECK_LT(last, mesh.patches.size(), "merged rectangles' patches exist");
    }
  }
  targets_.reserve(merged.primitives.size());
  for (std::size_t i = 0; i < merged.primitives.size(); ++i) {
    const std::uint32_t target = merged.primitive_target[i];
    const std::uint32_t face_id = merged.primitive_face[i];
    UR_CHECK_LT(face_id, mesh.faces.size(), "merged primitive faces exist");
    if (target < mesh::MergedPrimitives::kRectangleTarget) {
      UR_CHECK(target < mesh.patches.size() && mesh.patches[target].face_id == face_id,
               "a kept primitive's patch exists, on its face");
    } else {
      const std::uint32_t rectangle = target - mesh::MergedPrimitives::kRectangleTarget;
      UR_CHECK(
          rectangle < merged.rectangles.size() && merged.rectangles[rectangle].face_id == face_id,
          "a merged primitive's rectangle exists, on its face");
    }
    targets_.push_back({target, face_id});
  }
  frames_.reserve(mesh.faces.size());
  for (const mesh::Face& face : mesh.faces) frames_.push_back(face.frame);
  rectangles_.rectangles = merged.rectangles;
  rectangles_.first_patch_of_row = merged.first_patch_of_row;
}

}  // namespace urbanray::rt
