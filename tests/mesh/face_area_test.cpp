// Face areas against analytic values, and patch areas summing to them (closure).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_invariants.h"
#include "mesh/mesh_test_scenes.h"

namespace urbanray::mesh {
namespace {

using testing::box_building;
using testing::footprint_building;
using testing::make_scene;

void expect_areas(const Mesh& mesh, const std::vector<double>& expected) {
  ASSERT_EQ(mesh.faces.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(mesh.faces[i].area_m2, expected[i], 1e-9 * expected[i]) << "face " << i;
  }
}

class FaceAreaAtPatchSize : public ::testing::TestWithParam<double> {};

TEST_P(FaceAreaAtPatchSize, Box) {
  const Mesh mesh = build_mesh(make_scene(GetParam(), {box_building(1, {3, 4}, 20, 10, 30)}));
  expect_areas(mesh, {600, 300, 600, 300, 200});
  testing::expect_patch_area_closure(mesh);
}

TEST_P(FaceAreaAtPatchSize, RotatedBox) {
  const Mesh mesh = build_mesh(make_scene(GetParam(), {box_building(1, {-7, 2}, 14, 9, 11, 30.0)}));
  expect_areas(mesh, {14 * 11, 9 * 11, 14 * 11, 9 * 11, 14 * 9});
  testing::expect_patch_area_closure(mesh);
}

TEST_P(FaceAreaAtPatchSize, LShapedFootprint) {
  const Mesh mesh = build_mesh(
      make_scene(GetParam(),
                 {footprint_building(1, {{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}}, 7)}));
  expect_areas(mesh, {70, 28, 42, 42, 28, 70, 64});
  testing::expect_patch_area_closure(mesh);
}

TEST_P(FaceAreaAtPatchSize, UShapedFootprint) {
  const Mesh mesh = build_mesh(make_scene(
      GetParam(),
      {footprint_building(1, {{0, 0}, {12, 0}, {12, 10}, {8, 10}, {8, 3}, {4, 3}, {4, 10}, {0, 10}},
                          5)}));
  expect_areas(mesh, {60, 50, 20, 35, 20, 35, 20, 50, 92});
  testing::expect_patch_area_closure(mesh);
}

TEST_P(FaceAreaAtPatchSize, SizesThatAreNoMultipleOfThePatchSize) {
  const Mesh mesh =
      build_mesh(make_scene(GetParam(), {box_building(1, {0.35, -1.7}, 7.3, 4.1, 9.7, 0.0, 1.3)}));
  expect_areas(mesh, {7.3 * 9.7, 4.1 * 9.7, 7.3 * 9.7, 4.1 * 9.7, 7.3 * 4.1});
  testing::expect_patch_area_closure(mesh);
}

TEST_P(FaceAreaAtPatchSize, GroundWithHoles) {
  // Ground 100 x 100 minus: two overlapping 10 x 10 boxes (union 175), a box sticking out of
  // the east edge (50 inside), one out of the north-east corner (25 inside), a 45-degree box
  // (100), two boxes sharing an edge (50), a box along the west edge (40), one wholly
  // outside (0); an elevated building cuts nothing.
  const std::vector<scene::Building> buildings{
      box_building(1, {0, 0}, 10, 10, 20),
      box_building(2, {5, 5}, 10, 10, 15),
      box_building(3, {45, -10}, 10, 10, 8),
      box_building(4, {45, 45}, 10, 10, 8),
      box_building(5, {-30, -30}, 10, 10, 12, 45.0),
      box_building(6, {-20, 20}, 5, 5, 6),
      box_building(7, {-15, 20}, 5, 5, 9),
      box_building(8, {-50, -20}, 4, 10, 3),
      box_building(9, {70, 70}, 10, 10, 3),
      box_building(10, {20, -40}, 10, 10, 3, 0.0, 5.0),
  };
  const Mesh mesh =
      build_mesh(make_scene(GetParam(), buildings, {}, testing::ground(-50, -50, 50, 50)));
  ASSERT_EQ(mesh.faces.back().kind, SurfaceKind::ground);
  const double expected = 10000.0 - 175.0 - 50.0 - 25.0 - 100.0 - 50.0 - 40.0;
  EXPECT_NEAR(mesh.faces.back().area_m2, expected, 1e-9 * expected);
  testing::expect_patch_area_closure(mesh);
}

TEST_P(FaceAreaAtPatchSize, FreeTriangleTiltedQuadAndVerticalSurface) {
  const std::vector<scene::Surface> surfaces{
      testing::surface("triangle", {{0, 0, 1}, {2, 0, 1}, {0, 3, 1}}),
      testing::surface("tilted", {{0, 0, 0}, {4, 0, 0}, {4, 3, 3}, {0, 3, 3}}),
      testing::surface("vertical", {{1, 1, 0}, {4, 5, 0}, {4, 5, 2}, {1, 1, 2}}),
      testing::surface("tilted_triangle", {{0, 0, 0}, {3, 1, 1}, {1, 4, 2}}),
  };
  const Mesh mesh = build_mesh(make_scene(GetParam(), {}, surfaces));
  const Vec3 c = cross(Vec3{3, 1, 1}, Vec3{1, 4, 2});
  expect_areas(mesh, {3.0, 4.0 * 3.0 * std::sqrt(2.0), 10.0, 0.5 * length(c)});
  testing::expect_patch_area_closure(mesh);
}

TEST_P(FaceAreaAtPatchSize, ConcaveTiltedFreeSurface) {
  // An L of area 64 in the plane z = y (scaled by sqrt 2 along y).
  std::vector<Vec3> polygon;
  for (const Vec2 p : std::vector<Vec2>{{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}}) {
    polygon.push_back({p.x, p.y, p.y});
  }
  const Mesh mesh = build_mesh(make_scene(GetParam(), {}, {testing::surface("l", polygon)}));
  expect_areas(mesh, {64.0 * std::sqrt(2.0)});
  testing::expect_patch_area_closure(mesh);
}

INSTANTIATE_TEST_SUITE_P(PatchSizes, FaceAreaAtPatchSize,
                         ::testing::Values(0.5, 1.0, 2.5, 3.0, 7.0, 1000.0));

}  // namespace
}  // namespace urbanray::mesh
