// Meshes built by hand for the ray-tracer tests, independent of build_mesh: faces with
// frames, patches with their cells, primitives and primitive_patch, filled in directly.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.h"
#include "mesh/mesh.h"

namespace urbanray::rt::testing {

// The frame with the given origin and in-plane axes (orthonormal); normal = cross(u, v).
mesh::FaceFrame make_frame(const Vec3& origin, const Vec3& u_axis, const Vec3& v_axis);

class TestMeshBuilder {
 public:
  // A new face with that frame; returns its id.
  std::uint32_t add_face(const mesh::FaceFrame& frame,
                         mesh::SurfaceKind kind = mesh::SurfaceKind::free);

  // A patch of the face made of one primitive: a planar convex quad (4 corners) or a
  // triangle (3 corners, stored with v3 == v2), corners in face (u, v) coordinates
  // counter-clockwise seen from the front. Returns the patch id, which is also the
  // primitive id when every patch has one primitive.
  std::uint32_t add_patch(std::uint32_t face_id, std::span<const Vec2> corners_uv);

  // A columns x rows grid of square cells of side cell_m from the face origin, one quad
  // patch per cell (row-major), neighbouring cells sharing their vertices: a watertight
  // surface. Returns the first patch id.
  std::uint32_t add_grid(std::uint32_t face_id, std::uint32_t columns, std::uint32_t rows,
                         double cell_m);

  const mesh::Mesh& mesh() const { return mesh_; }
  mesh::Mesh take() { return std::move(mesh_); }

 private:
  std::uint32_t add_vertex(std::uint32_t face_id, Vec2 uv);
  std::uint32_t add_patch_with_primitive(std::uint32_t face_id,
                                         const std::array<std::uint32_t, 4>& primitive, Vec2 min_uv,
                                         Vec2 max_uv, double area_m2, Vec2 centroid_uv);

  mesh::Mesh mesh_;
};

// The corners of primitive `id` (four, the last repeated for a triangle), in world
// coordinates as the tracers see them.
std::array<Vec3, 4> primitive_corners(const mesh::Mesh& mesh, std::uint32_t id);

}  // namespace urbanray::rt::testing
