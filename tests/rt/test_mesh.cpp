#include "test_mesh.h"

#include <algorithm>
#include <stdexcept>

namespace urbanray::rt::testing {

mesh::FaceFrame make_frame(const Vec3& origin, const Vec3& u_axis, const Vec3& v_axis) {
  return {origin, u_axis, v_axis, cross(u_axis, v_axis)};
}

std::uint32_t TestMeshBuilder::add_face(const mesh::FaceFrame& frame, mesh::SurfaceKind kind) {
  mesh::Face face;
  face.id = static_cast<std::uint32_t>(mesh_.faces.size());
  face.kind = kind;
  face.frame = frame;
  mesh_.faces.push_back(face);
  return face.id;
}

std::uint32_t TestMeshBuilder::add_vertex(std::uint32_t face_id, Vec2 uv) {
  mesh_.vertices.push_back(to_float(mesh_.faces[face_id].frame.to_world(uv)));
  return static_cast<std::uint32_t>(mesh_.vertices.size() - 1);
}

std::uint32_t TestMeshBuilder::add_patch_with_primitive(
    std::uint32_t face_id, const std::array<std::uint32_t, 4>& primitive, Vec2 min_uv, Vec2 max_uv,
    double area_m2, Vec2 centroid_uv) {
  mesh::Face& face = mesh_.faces[face_id];
  mesh::Patch patch;
  patch.id = static_cast<std::uint32_t>(mesh_.patches.size());
  patch.face_id = face_id;
  patch.kind = face.kind;
  patch.cell.min_m = min_uv;
  patch.cell.max_m = max_uv;
  patch.centroid_m = face.frame.to_world(centroid_uv);
  patch.normal = face.frame.normal;
  patch.area_m2 = area_m2;
  patch.first_primitive = static_cast<std::uint32_t>(mesh_.primitives.size());
  patch.primitive_count = 1;
  face.area_m2 += area_m2;
  mesh_.patches.push_back(patch);
  mesh_.primitives.push_back(primitive);
  mesh_.primitive_patch.push_back(patch.id);
  return patch.id;
}

std::uint32_t TestMeshBuilder::add_patch(std::uint32_t face_id, std::span<const Vec2> corners_uv) {
  if (corners_uv.size() != 3 && corners_uv.size() != 4) {
    throw std::invalid_argument("a test patch is a triangle or a quad");
  }
  std::array<std::uint32_t, 4> primitive{};
  Vec2 min_uv = corners_uv[0];
  Vec2 max_uv = corners_uv[0];
  Vec2 sum_uv;
  for (std::size_t i = 0; i < corners_uv.size(); ++i) {
    primitive[i] = add_vertex(face_id, corners_uv[i]);
    min_uv = {std::min(min_uv.x, corners_uv[i].x), std::min(min_uv.y, corners_uv[i].y)};
    max_uv = {std::max(max_uv.x, corners_uv[i].x), std::max(max_uv.y, corners_uv[i].y)};
    sum_uv = sum_uv + corners_uv[i];
  }
  if (corners_uv.size() == 3) primitive[3] = primitive[2];
  // Shoelace area; the vertex mean stands in for the centroid (unused by the tracers).
  double twice_area = 0.0;
  for (std::size_t i = 0; i < corners_uv.size(); ++i) {
    twice_area += cross(corners_uv[i], corners_uv[(i + 1) % corners_uv.size()]);
  }
  return add_patch_with_primitive(face_id, primitive, min_uv, max_uv, 0.5 * twice_area,
                                  sum_uv * (1.0 / static_cast<double>(corners_uv.size())));
}

std::uint32_t TestMeshBuilder::add_grid(std::uint32_t face_id, std::uint32_t columns,
                                        std::uint32_t rows, double cell_m) {
  // Vertex (i, j) at (i * cell, j * cell), shared by up to four cells.
  std::vector<std::uint32_t> vertex_ids;
  for (std::uint32_t j = 0; j <= rows; ++j) {
    for (std::uint32_t i = 0; i <= columns; ++i) {
      vertex_ids.push_back(add_vertex(face_id, {i * cell_m, j * cell_m}));
    }
  }
  const auto vertex = [&](std::uint32_t i, std::uint32_t j) {
    return vertex_ids[j * (columns + 1) + i];
  };
  const auto first = static_cast<std::uint32_t>(mesh_.patches.size());
  for (std::uint32_t j = 0; j < rows; ++j) {
    for (std::uint32_t i = 0; i < columns; ++i) {
      const Vec2 min_uv{i * cell_m, j * cell_m};
      const Vec2 max_uv{(i + 1) * cell_m, (j + 1) * cell_m};
      add_patch_with_primitive(
          face_id, {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)}, min_uv,
          max_uv, cell_m * cell_m, (min_uv + max_uv) * 0.5);
    }
  }
  return first;
}

std::array<Vec3, 4> primitive_corners(const mesh::Mesh& mesh, std::uint32_t id) {
  std::array<Vec3, 4> corners;
  for (std::size_t i = 0; i < 4; ++i) corners[i] = to_double(mesh.vertices[mesh.primitives[id][i]]);
  return corners;
}

}  // namespace urbanray::rt::testing
