#include "mesh/mesh_invariants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "mesh/polygon.h"

namespace urbanray::mesh::testing {
namespace {

// Face coordinates of float vertices are good to about float epsilon times the size of the
// world coordinates involved.
double float_tolerance(const Face& face) {
  const double scale = std::abs(face.frame.origin.x) + std::abs(face.frame.origin.y) +
                       std::abs(face.frame.origin.z) + face.extent_m.x + face.extent_m.y;
  return 8.0 * 1.2e-7 * (1.0 + scale);
}

double area_of(std::span<const Vec2> polygon) { return signed_area(polygon); }

}  // namespace

std::vector<Vec2> primitive_in_face(const Mesh& mesh, std::size_t primitive, const Face& face) {
  const auto& quad = mesh.primitives[primitive];
  const std::size_t count = quad[2] == quad[3] ? 3 : 4;
  std::vector<Vec2> polygon;
  for (std::size_t k = 0; k < count; ++k) {
    polygon.push_back(face.frame.to_face(to_double(mesh.vertices[quad[k]])));
  }
  return polygon;
}

void expect_patch_area_closure(const Mesh& mesh, double relative) {
  std::vector<double> patch_sum(mesh.faces.size(), 0.0);
  for (const Patch& patch : mesh.patches) patch_sum[patch.face_id] += patch.area_m2;
  for (const Face& face : mesh.faces) {
    EXPECT_NEAR(patch_sum[face.id], face.area_m2, relative * face.area_m2)
        << "face " << face.id << " (" << to_string(face.kind) << ")";
  }
}

void expect_patches_fit_cells(const Mesh& mesh, double patch_size_m) {
  std::tuple<std::uint32_t, std::uint32_t, std::uint32_t> previous{0, 0, 0};
  for (std::size_t i = 0; i < mesh.patches.size(); ++i) {
    const Patch& patch = mesh.patches[i];
    ASSERT_EQ(patch.id, i);
    ASSERT_LT(patch.face_id, mesh.faces.size());
    const Face& face = mesh.faces[patch.face_id];
    EXPECT_EQ(patch.kind, face.kind);
    EXPECT_EQ(patch.building_id, face.building_id);
    EXPECT_EQ(patch.material, face.material);
    EXPECT_EQ(patch.normal, face.frame.normal);

    // Face order, then row-major, each cell once.
    const std::tuple<std::uint32_t, std::uint32_t, std::uint32_t> key{patch.face_id, patch.cell.row,
                                                                      patch.cell.column};
    if (i > 0) {
      EXPECT_LT(previous, key) << "patch " << i;
    }
    previous = key;

    const PatchCell& cell = patch.cell;
    const double width = cell.max_m.x - cell.min_m.x;
    const double height = cell.max_m.y - cell.min_m.y;
    EXPECT_GT(width, 0.0);
    EXPECT_GT(height, 0.0);
    EXPECT_LE(width, patch_size_m * (1.0 + 1e-9));
    EXPECT_LE(height, patch_size_m * (1.0 + 1e-9));
    EXPECT_GE(cell.min_m.x, 0.0);
    EXPECT_GE(cell.min_m.y, 0.0);
    EXPECT_LE(cell.max_m.x, face.extent_m.x);
    EXPECT_LE(cell.max_m.y, face.extent_m.y);
    const double cell_area = width * height;
    EXPECT_GT(patch.area_m2, 0.0);
    EXPECT_LE(patch.area_m2, cell_area * (1.0 + 1e-12));

    const double tol = float_tolerance(face);
    const Vec2 centroid = face.frame.to_face(patch.centroid_m);
    EXPECT_GE(centroid.x, cell.min_m.x - 1e-9);
    EXPECT_LE(centroid.x, cell.max_m.x + 1e-9);
    EXPECT_GE(centroid.y, cell.min_m.y - 1e-9);
    EXPECT_LE(centroid.y, cell.max_m.y + 1e-9);
    EXPECT_NEAR(dot(patch.centroid_m - face.frame.origin, face.frame.normal), 0.0, 1e-9);

    ASSERT_GE(patch.primitive_count, 1u);
    double primitive_area = 0.0;
    for (std::uint32_t k = 0; k < patch.primitive_count; ++k) {
      const std::size_t p = patch.first_primitive + k;
      for (std::uint32_t index : mesh.primitives[p]) {
        const Vec3 world = to_double(mesh.vertices[index]);
        const Vec2 uv = face.frame.to_face(world);
        EXPECT_GE(uv.x, cell.min_m.x - tol) << "patch " << i;
        EXPECT_LE(uv.x, cell.max_m.x + tol) << "patch " << i;
        EXPECT_GE(uv.y, cell.min_m.y - tol) << "patch " << i;
        EXPECT_LE(uv.y, cell.max_m.y + tol) << "patch " << i;
        EXPECT_NEAR(dot(world - face.frame.origin, face.frame.normal), 0.0, tol) << "patch " << i;
      }
      primitive_area += area_of(primitive_in_face(mesh, p, face));
    }
    // The primitives cover the patch's area (up to float vertices).
    EXPECT_NEAR(primitive_area, patch.area_m2, tol * (width + height) * 4.0) << "patch " << i;

    if (std::abs(patch.area_m2 - cell_area) <= 1e-12 * cell_area) {
      ASSERT_EQ(patch.primitive_count, 1u) << "full cell, patch " << i;
      const auto corners = primitive_in_face(mesh, patch.first_primitive, face);
      ASSERT_EQ(corners.size(), 4u) << "full cell, patch " << i;
      const Vec2 expected[4] = {
          cell.min_m, {cell.max_m.x, cell.min_m.y}, cell.max_m, {cell.min_m.x, cell.max_m.y}};
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(corners[k].x, expected[k].x, tol) << "patch " << i << " corner " << k;
        EXPECT_NEAR(corners[k].y, expected[k].y, tol) << "patch " << i << " corner " << k;
      }
    }
  }
}

void expect_primitives_consistent(const Mesh& mesh) {
  ASSERT_EQ(mesh.primitive_patch.size(), mesh.primitives.size());
  std::size_t covered = 0;
  std::size_t next_primitive = 0;
  for (const Patch& patch : mesh.patches) {
    EXPECT_EQ(patch.first_primitive, next_primitive) << "patch " << patch.id;
    next_primitive = patch.first_primitive + patch.primitive_count;
    for (std::uint32_t k = 0; k < patch.primitive_count; ++k) {
      ASSERT_LT(patch.first_primitive + k, mesh.primitive_patch.size());
      EXPECT_EQ(mesh.primitive_patch[patch.first_primitive + k], patch.id);
    }
    covered += patch.primitive_count;
  }
  EXPECT_EQ(covered, mesh.primitives.size());

  std::size_t triangles = 0;
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    const auto& quad = mesh.primitives[p];
    for (std::uint32_t index : quad) ASSERT_LT(index, mesh.vertices.size());
    triangles += quad[2] == quad[3] ? 1 : 2;
    const Face& face = mesh.faces[mesh.patches[mesh.primitive_patch[p]].face_id];

    // Orientation and planarity from the vertex order, in double.
    std::vector<Vec3> polygon;
    for (std::size_t k = 0; k < (quad[2] == quad[3] ? 3u : 4u); ++k) {
      polygon.push_back(to_double(mesh.vertices[quad[k]]));
    }
    const double tol = float_tolerance(face);
    const Vec3 newell = newell_normal(polygon);
    const double area = 0.5 * length(newell);
    if (area > 1e-9) {
      // Moving vertices by up to tol tilts the normal by about tol * perimeter / (2 area).
      double perimeter = 0.0;
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        perimeter += length(polygon[(k + 1) % polygon.size()] - polygon[k]);
      }
      const Vec3 n = newell / (2.0 * area);
      EXPECT_GT(dot(n, face.frame.normal), 0.0) << "primitive " << p;
      EXPECT_LE(length(cross(n, face.frame.normal)), 1e-9 + tol * perimeter / (2.0 * area))
          << "primitive " << p;
    }
    // Convex: every corner turns left seen from the front.
    const auto uv = primitive_in_face(mesh, p, face);
    for (std::size_t k = 0; k < uv.size(); ++k) {
      const Vec2 a = uv[k];
      const Vec2 b = uv[(k + 1) % uv.size()];
      const Vec2 c = uv[(k + 2) % uv.size()];
      EXPECT_GE(cross(b - a, c - b), -tol * (length(b - a) + length(c - b)))
          << "primitive " << p << " corner " << k;
    }
  }
  EXPECT_EQ(mesh.triangle_count(), triangles);
}

void expect_frames_orthonormal(const Mesh& mesh) {
  for (const Face& face : mesh.faces) {
    const FaceFrame& f = face.frame;
    EXPECT_NEAR(length(f.u_axis), 1.0, 1e-12) << "face " << face.id;
    EXPECT_NEAR(length(f.v_axis), 1.0, 1e-12) << "face " << face.id;
    EXPECT_NEAR(length(f.normal), 1.0, 1e-12) << "face " << face.id;
    EXPECT_NEAR(dot(f.u_axis, f.v_axis), 0.0, 1e-12) << "face " << face.id;
    EXPECT_NEAR(dot(f.u_axis, f.normal), 0.0, 1e-12) << "face " << face.id;
    EXPECT_NEAR(dot(f.v_axis, f.normal), 0.0, 1e-12) << "face " << face.id;
    const Vec3 n = cross(f.u_axis, f.v_axis);
    EXPECT_NEAR(length(n - f.normal), 0.0, 1e-12) << "face " << face.id;
    for (const Vec2 uv : {Vec2{0.0, 0.0}, Vec2{1.5, -2.0}, face.extent_m}) {
      const Vec2 back = f.to_face(f.to_world(uv));
      EXPECT_NEAR(back.x, uv.x, 1e-9);
      EXPECT_NEAR(back.y, uv.y, 1e-9);
    }
    // The outline lies in [0, extent].
    for (const auto& ring : face.outline.included) {
      for (const Vec2& p : ring) {
        EXPECT_GE(p.x, 0.0);
        EXPECT_GE(p.y, 0.0);
        EXPECT_LE(p.x, face.extent_m.x);
        EXPECT_LE(p.y, face.extent_m.y);
      }
    }
  }
}

void expect_mesh_invariants(const Mesh& mesh, double patch_size_m) {
  expect_frames_orthonormal(mesh);
  expect_patch_area_closure(mesh);
  expect_patches_fit_cells(mesh, patch_size_m);
  expect_primitives_consistent(mesh);
}

bool inside_ring(std::span<const Vec2> ring, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[i];
    const Vec2 b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

bool inside_outline(const FaceOutline& outline, Vec2 p) {
  const bool in_included = std::any_of(outline.included.begin(), outline.included.end(),
                                       [&](const auto& ring) { return inside_ring(ring, p); });
  const bool in_excluded = std::any_of(outline.excluded.begin(), outline.excluded.end(),
                                       [&](const auto& ring) { return inside_ring(ring, p); });
  return in_included && !in_excluded;
}

}  // namespace urbanray::mesh::testing
