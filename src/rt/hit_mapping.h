// From a backend's raw hit (primitive id, ray parameter t) to the Hit every backend reports.
// One definition shared by all backends, so that they agree on the patch, the face (u, v)
// coordinates and the side whenever they agree on the primitive and the distance.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/merged_primitives.h"
#include "mesh/mesh.h"
#include "rt/ray.h"

namespace urbanray::rt {

class HitMapper {
 public:
  // Copies what the mapping needs out of the mesh (8 bytes per primitive, a frame per face),
  // so that a hit costs two dependent loads instead of three scattered ones. Checks
  // (aborting on failure) that every primitive's vertices and patch, and every patch's face,
  // exist.
  explicit HitMapper(const mesh::Mesh& mesh);
  // The hits of the merged primitives of the mesh (mesh/merged_primitives.h): a kept
  // primitive's patch is known, a merged rectangle's is found from face_uv_m (patch_at).
  // Copies the rectangles; checks the primitives' vertices, targets and faces.
  HitMapper(const mesh::Mesh& mesh, const mesh::MergedPrimitives& merged);

  // The Hit of a ray (origin, direction) on primitive `primitive_id` at ray parameter `t`:
  //   patch_id = mesh.primitive_patch[primitive_id] (or the merged rectangle's patch at
  //   face_uv_m), primitive_id, distance = t,
  //   face_uv_m = face.frame.to_face(origin + t * direction), evaluated in double,
  //   front = dot(direction, face normal) < 0 (the ray arrived from the normal side).
  // Written field by field into `hit`: the fast path for batches, inline because it runs
  // once per hit.
  void map(const Vec3f& origin, const Vec3f& direction, std::uint32_t primitive_id, float t,
           Hit& hit) const {
    const Target target = targets_[primitive_id];
    const mesh::FaceFrame& frame = frames_[target.face_id];
    const Vec3 d = to_double(direction);
    const Vec3 point = to_double(origin) + d * static_cast<double>(t);
    hit.face_uv_m = frame.to_face(point);
    // Never taken for a mesh's own primitives, so predicted.
    hit.patch_id =
        target.patch_id < mesh::MergedPrimitives::kRectangleTarget
            ? target.patch_id
            : rectangles_.patch_at(target.patch_id - mesh::MergedPrimitives::kRectangleTarget,
                                   hit.face_uv_m);
    hit.primitive_id = primitive_id;
    hit.distance = t;
    hit.front = dot(d, frame.normal) < 0.0;
  }
  Hit map(const Ray& ray, std::uint32_t primitive_id, float t) const {
    Hit hit;
    map(ray.origin, ray.direction, primitive_id, t, hit);
    return hit;
  }

  // A hint that `primitive_id` will be mapped soon: batches issue it for a whole packet
  // first, so that the packet's table loads overlap instead of queueing.
  void prefetch(std::uint32_t primitive_id) const { __builtin_prefetch(&targets_[primitive_id]); }

  // A miss, written field by field.
  static void clear(Hit& hit) {
    hit.patch_id = kNoPatch;
    hit.primitive_id = kNoPatch;
    hit.distance = kInfinity;
    hit.face_uv_m = {};
    hit.front = false;
  }

 private:
  struct Target {
    std::uint32_t patch_id;  // or kRectangleTarget + a rectangle of rectangles_
    std::uint32_t face_id;
  };

  std::vector<Target> targets_;          // per primitive
  std::vector<mesh::FaceFrame> frames_;  // per face
  // The merged rectangles and their rows' patches (no primitives: those the backend holds).
  mesh::MergedPrimitives rectangles_;
};

}  // namespace urbanray::rt
