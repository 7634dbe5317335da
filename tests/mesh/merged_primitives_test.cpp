// Merged primitives (mesh/merged_primitives.h): the same surfaces as the mesh's primitives,
// whole cells merged into rectangles that find each point's patch, clipped cells kept.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "mesh/merged_primitives.h"
#include "mesh/mesh.h"
#include "mesh/mesh_test_scenes.h"
#include "support/random_city.h"

namespace urbanray::mesh {
namespace {

using testing::box_building;
using testing::make_scene;

// The area of a planar convex quad (a triangle when v2 == v3), in double.
double quad_area_m2(const std::vector<Vec3f>& vertices, const std::array<std::uint32_t, 4>& quad) {
  const Vec3 a = to_double(vertices[quad[0]]);
  const Vec3 b = to_double(vertices[quad[1]]);
  const Vec3 c = to_double(vertices[quad[2]]);
  const Vec3 d = to_double(vertices[quad[3]]);
  return 0.5 * length(cross(b - a, c - a)) + 0.5 * length(cross(c - a, d - a));
}

// Per face: the area of its primitives.
std::vector<double> face_areas(const Mesh& mesh) {
  std::vector<double> area(mesh.faces.size(), 0.0);
  for (std::size_t i = 0; i < mesh.primitives.size(); ++i) {
    area[mesh.patches[mesh.primitive_patch[i]].face_id] +=
        quad_area_m2(mesh.vertices, mesh.primitives[i]);
  }
  return area;
}
std::vector<double> face_areas(const Mesh& mesh, const MergedPrimitives& merged) {
  std::vector<double> area(mesh.faces.size(), 0.0);
  for (std::size_t i = 0; i < merged.primitives.size(); ++i) {
    area[merged.primitive_face[i]] += quad_area_m2(merged.vertices, merged.primitives[i]);
  }
  return area;
}

// Each whole cell's patch in exactly one rectangle, found there by patch_at at its cell's
// centre and near its corners; each clipped cell's primitives kept with its own patch.
void expect_every_patch_once(const Mesh& mesh, const MergedPrimitives& merged) {
  std::vector<int> seen(mesh.patches.size(), 0);
  for (std::uint32_t r = 0; r < merged.rectangles.size(); ++r) {
    const CellRectangle& rectangle = merged.rectangles[r];
    for (std::uint32_t row = 0; row < rectangle.rows; ++row) {
      for (std::uint32_t column = 0; column < rectangle.columns; ++column) {
        const std::uint32_t patch_id =
            merged.first_patch_of_row[rectangle.first_row + row] + column;
        ASSERT_LT(patch_id, mesh.patches.size());
        const Patch& patch = mesh.patches[patch_id];
        ++seen[patch_id];
        EXPECT_EQ(patch.face_id, rectangle.face_id);
        const Vec2 size = patch.cell.max_m - patch.cell.min_m;
        EXPECT_DOUBLE_EQ(patch.area_m2, size.x * size.y) << "a whole cell";
        for (const Vec2 at : {Vec2{0.5, 0.5}, Vec2{1e-6, 1e-6}, Vec2{1.0 - 1e-6, 1.0 - 1e-6}}) {
          const Vec2 point{patch.cell.min_m.x + at.x * size.x, patch.cell.min_m.y + at.y * size.y};
          EXPECT_EQ(merged.patch_at(r, point), patch_id);
        }
      }
    }
  }
  for (std::size_t i = 0; i < merged.primitives.size(); ++i) {
    const std::uint32_t target = merged.primitive_target[i];
    if (target >= MergedPrimitives::kRectangleTarget) continue;
    ASSERT_LT(target, mesh.patches.size());
    EXPECT_EQ(mesh.patches[target].face_id, merged.primitive_face[i]);
    // A clipped cell's primitives are all kept: count the patch once.
    if (seen[target] == 0) seen[target] = 1;
  }
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    EXPECT_EQ(seen[p], 1) << "patch " << p;
  }
}

void expect_same_surfaces(const Mesh& mesh, const MergedPrimitives& merged) {
  const std::vector<double> mesh_area = face_areas(mesh);
  const std::vector<double> merged_area = face_areas(mesh, merged);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    // Float vertices: the areas agree to float rounding of the coordinates.
    EXPECT_NEAR(merged_area[f], mesh_area[f], 1e-5 * std::max(1.0, mesh_area[f])) << "face " << f;
  }
}

TEST(MergedPrimitives, ABoxsWallsAndRoofAreOneQuadEach) {
  const Mesh mesh = build_mesh(make_scene(1.0, {box_building(1, {0, 0}, 4, 3, 5)}));
  ASSERT_EQ(mesh.faces.size(), 5u);
  ASSERT_EQ(mesh.patches.size(), 2u * 4u * 5u + 2u * 3u * 5u + 4u * 3u);
  const MergedPrimitives merged = merge_primitives(mesh);
  ASSERT_EQ(merged.primitives.size(), 5u);
  ASSERT_EQ(merged.rectangles.size(), 5u);
  // Only the corners are used: 4 per face.
  EXPECT_EQ(merged.vertices.size(), 5u * 4u);
  expect_same_surfaces(mesh, merged);
  expect_every_patch_once(mesh, merged);
  // A corner of a merged quad is the mesh's own vertex, bit for bit.
  const Face& wall = mesh.faces[0];
  const Vec3f corner = merged.vertices[merged.primitives[0][2]];
  EXPECT_EQ(to_double(corner).z, 5.0);
  EXPECT_NEAR(length(to_double(corner) - wall.frame.to_world(wall.extent_m)), 0.0, 1e-5);
}

TEST(MergedPrimitives, TheGroundAroundARotatedBuildingKeepsItsClippedCells) {
  const Mesh mesh = build_mesh(
      make_scene(1.5, {box_building(1, {0.2, 0.1}, 7, 5, 6, 25.0)},
                 {testing::surface("tilted", {{0, 0, 0}, {4, 0, 0}, {4, 3, 3}, {0, 3, 3}})},
                 testing::ground(-5, -5, 12, 12)));
  const MergedPrimitives merged = merge_primitives(mesh);
  EXPECT_LT(merged.primitives.size(), mesh.primitives.size() / 2);
  expect_same_surfaces(mesh, merged);
  expect_every_patch_once(mesh, merged);
}

TEST(MergedPrimitives, ARandomCityShrinksManyFold) {
  const scene::Scene scene = support::make_random_box_city(40, 3, 5.0);
  const Mesh mesh = build_mesh(scene);
  const MergedPrimitives merged = merge_primitives(mesh);
  EXPECT_LT(10 * merged.primitives.size(), mesh.primitives.size());
  expect_same_surfaces(mesh, merged);
  expect_every_patch_once(mesh, merged);
}

TEST(MergedPrimitives, PointsJustOutsideARectangleTakeItsNearestCell) {
  const Mesh mesh = build_mesh(make_scene(1.0, {box_building(1, {0, 0}, 4, 3, 5)}));
  const MergedPrimitives merged = merge_primitives(mesh);
  const CellRectangle& wall = merged.rectangles[0];
  const std::uint32_t first = merged.first_patch_of_row[wall.first_row];
  const std::uint32_t last =
      merged.first_patch_of_row[wall.first_row + wall.rows - 1] + wall.columns - 1;
  EXPECT_EQ(merged.patch_at(0, {-1e-9, -1e-9}), first);
  EXPECT_EQ(merged.patch_at(0, {1e9, 1e9}), last);
  EXPECT_EQ(merged.patch_at(0, {std::nan(""), 0.5}), first);
}

}  // namespace
}  // namespace urbanray::mesh
