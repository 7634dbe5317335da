// Face frames: right-handed and orthonormal, walls facing out of their footprint with u
// horizontal and v up, roofs up, the ground east/north, free surfaces by Newell's method.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/input_error.h"
#include "mesh/face_builder.h"
#include "mesh/mesh.h"
#include "mesh/mesh_invariants.h"
#include "mesh/mesh_test_scenes.h"
#include "mesh/polygon.h"

namespace urbanray::mesh {
namespace {

using testing::box_building;
using testing::footprint_building;
using testing::make_scene;

void expect_vec_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// Walls: u horizontal, v up, origin at the edge's start on the base, and a point just in
// front of the wall's middle lies outside the footprint (outward normal, concave ones too).
void expect_wall_frames(const std::vector<Face>& faces, const scene::Building& building,
                        std::size_t first_face) {
  const auto& footprint = building.footprint_m;
  for (std::size_t i = 0; i < footprint.size(); ++i) {
    const Face& wall = faces[first_face + i];
    const Vec2 a = footprint[i];
    const Vec2 b = footprint[(i + 1) % footprint.size()];
    ASSERT_EQ(wall.kind, SurfaceKind::wall);
    EXPECT_EQ(wall.building_id, building.id);
    EXPECT_EQ(wall.frame.u_axis.z, 0.0);
    expect_vec_near(wall.frame.v_axis, {0, 0, 1});
    EXPECT_EQ(wall.frame.normal.z, 0.0);
    expect_vec_near(wall.frame.origin, {a.x, a.y, building.base_height_m});
    EXPECT_NEAR(wall.extent_m.x, length(b - a), 1e-12);
    EXPECT_DOUBLE_EQ(wall.extent_m.y, building.height_m);
    // The wall's far end is at u = extent.
    const Vec3 end = wall.frame.to_world({wall.extent_m.x, 0.0});
    expect_vec_near(end, {b.x, b.y, building.base_height_m}, 1e-12);
    const Vec2 middle = (a + b) * 0.5;
    const Vec2 out{middle.x + 1e-3 * wall.frame.normal.x, middle.y + 1e-3 * wall.frame.normal.y};
    const Vec2 in{middle.x - 1e-3 * wall.frame.normal.x, middle.y - 1e-3 * wall.frame.normal.y};
    EXPECT_FALSE(testing::inside_ring(footprint, out)) << "wall " << i;
    EXPECT_TRUE(testing::inside_ring(footprint, in)) << "wall " << i;
  }
}

TEST(FaceFrames, BoxWallsFaceAwayFromTheCentroidAndRoofFacesUp) {
  const auto building = box_building(7, {2, 3}, 20, 10, 30);
  const auto faces = build_faces(make_scene(1.0, {building}));
  ASSERT_EQ(faces.size(), 5u);
  expect_wall_frames(faces, building, 0);
  const Vec2 centroid{12, 8};
  for (std::size_t i = 0; i < 4; ++i) {
    const Face& wall = faces[i];
    const Vec3 middle = wall.frame.to_world(wall.extent_m * 0.5);
    EXPECT_GT(dot(wall.frame.normal, middle - Vec3{centroid.x, centroid.y, middle.z}), 0.0);
  }
  // South wall first: from (2, 3) east, facing south.
  expect_vec_near(faces[0].frame.u_axis, {1, 0, 0});
  expect_vec_near(faces[0].frame.normal, {0, -1, 0});
  const Face& roof = faces[4];
  EXPECT_EQ(roof.kind, SurfaceKind::roof);
  expect_vec_near(roof.frame.normal, {0, 0, 1});
  expect_vec_near(roof.frame.u_axis, {1, 0, 0});
  expect_vec_near(roof.frame.origin, {2, 3, 30});
  EXPECT_NEAR(roof.extent_m.x, 20.0, 1e-12);
  EXPECT_NEAR(roof.extent_m.y, 10.0, 1e-12);
}

TEST(FaceFrames, RotatedBoxRoofFollowsTheRotation) {
  const auto building = box_building(1, {5, -4}, 12, 6, 9, 30.0, 2.0);
  const auto faces = build_faces(make_scene(1.0, {building}));
  ASSERT_EQ(faces.size(), 5u);
  expect_wall_frames(faces, building, 0);
  const double a = 30.0 * std::numbers::pi / 180.0;
  const Face& roof = faces[4];
  expect_vec_near(roof.frame.u_axis, {std::cos(a), std::sin(a), 0});
  expect_vec_near(roof.frame.v_axis, {-std::sin(a), std::cos(a), 0});
  expect_vec_near(roof.frame.origin, {5, -4, 11}, 1e-12);
  EXPECT_NEAR(roof.extent_m.x, 12.0, 1e-12);
  EXPECT_NEAR(roof.extent_m.y, 6.0, 1e-12);
}

TEST(FaceFrames, ConcaveFootprintWallsFaceOut) {
  const auto l_shape =
      footprint_building(1, {{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}}, 8);
  const auto u_shape = footprint_building(
      2, {{20, 0}, {32, 0}, {32, 10}, {28, 10}, {28, 3}, {24, 3}, {24, 10}, {20, 10}}, 5);
  const auto faces = build_faces(make_scene(1.0, {l_shape, u_shape}));
  ASSERT_EQ(faces.size(), 7u + 9u);
  expect_wall_frames(faces, l_shape, 0);
  expect_wall_frames(faces, u_shape, 7);
  EXPECT_EQ(faces[6].kind, SurfaceKind::roof);
  EXPECT_EQ(faces[15].kind, SurfaceKind::roof);
}

TEST(FaceFrames, GroundIsEastNorthFromItsSouthWestCorner) {
  auto scene = make_scene(1.0, {}, {}, testing::ground(-50, -40, 60, 70));
  const auto faces = build_faces(scene);
  ASSERT_EQ(faces.size(), 1u);
  const Face& g = faces[0];
  EXPECT_EQ(g.kind, SurfaceKind::ground);
  EXPECT_FALSE(g.building_id.has_value());
  expect_vec_near(g.frame.origin, {-50, -40, 0});
  expect_vec_near(g.frame.u_axis, {1, 0, 0});
  expect_vec_near(g.frame.v_axis, {0, 1, 0});
  expect_vec_near(g.frame.normal, {0, 0, 1});
  EXPECT_DOUBLE_EQ(g.extent_m.x, 110.0);
  EXPECT_DOUBLE_EQ(g.extent_m.y, 110.0);
}

TEST(FaceFrames, FreeSurfacesByNewellsMethod) {
  const std::vector<scene::Surface> surfaces{
      testing::surface("up", {{0, 0, 1}, {2, 0, 1}, {0, 3, 1}}),
      testing::surface("down", {{0, 0, 5}, {0, 2, 5}, {2, 2, 5}, {2, 0, 5}}),
      testing::surface("south", {{0, 0, 0}, {3, 0, 0}, {3, 0, 2}, {0, 0, 2}}),
      testing::surface("tilted", {{0, 0, 0}, {4, 0, 0}, {4, 3, 3}, {0, 3, 3}}),
  };
  const auto faces = build_faces(make_scene(1.0, {}, surfaces));
  ASSERT_EQ(faces.size(), 4u);
  for (std::uint32_t i = 0; i < 4; ++i) {
    EXPECT_EQ(faces[i].kind, SurfaceKind::free);
    EXPECT_EQ(faces[i].surface_index, i);
  }
  expect_vec_near(faces[0].frame.normal, {0, 0, 1});
  expect_vec_near(faces[0].frame.u_axis, {1, 0, 0});
  expect_vec_near(faces[0].frame.v_axis, {0, 1, 0});
  expect_vec_near(faces[0].frame.origin, {0, 0, 1});
  expect_vec_near(faces[1].frame.normal, {0, 0, -1});
  expect_vec_near(faces[1].frame.u_axis, {1, 0, 0});
  expect_vec_near(faces[1].frame.v_axis, {0, -1, 0});
  expect_vec_near(faces[1].frame.origin, {0, 2, 5});  // (min u, min v): west, north
  expect_vec_near(faces[2].frame.normal, {0, -1, 0});
  expect_vec_near(faces[2].frame.u_axis, {1, 0, 0});
  expect_vec_near(faces[2].frame.v_axis, {0, 0, 1});
  const double h = std::sqrt(0.5);
  expect_vec_near(faces[3].frame.normal, {0, -h, h});
  expect_vec_near(faces[3].frame.u_axis, {1, 0, 0});
  expect_vec_near(faces[3].frame.v_axis, {0, h, h});
  // Every vertex maps back onto the face plane inside its extent.
  for (std::size_t i = 0; i < 4; ++i) {
    for (const Vec3& p : surfaces[i].polygon_m) {
      const Vec2 uv = faces[i].frame.to_face(p);
      EXPECT_GE(uv.x, -1e-12);
      EXPECT_GE(uv.y, -1e-12);
      EXPECT_LE(uv.x, faces[i].extent_m.x + 1e-12);
      EXPECT_LE(uv.y, faces[i].extent_m.y + 1e-12);
      expect_vec_near(faces[i].frame.to_world(uv), p, 1e-12);
    }
  }
}

TEST(FaceFrames, AllFramesOfAMixedSceneAreOrthonormal) {
  auto scene =
      make_scene(2.0,
                 {box_building(1, {0, 0}, 10, 8, 12, 17.0),
                  footprint_building(2, {{20, 0}, {30, 0}, {30, 4}, {24, 4}, {24, 9}, {20, 9}}, 6)},
                 {testing::surface("plate", {{1, 2, 3}, {4, 1, 5}, {3, 6, 4}})},
                 testing::ground(-20, -20, 40, 30));
  const Mesh mesh = build_mesh(scene);
  testing::expect_frames_orthonormal(mesh);
}

TEST(FaceFrames, ACollinearSurfaceIsAnInputError) {
  auto s = testing::surface("line", {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
  s.where = {"scene.xml", 12, 5};
  try {
    build_faces(make_scene(1.0, {}, {s}));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location().line, 12);
    EXPECT_EQ(e.message(),
              "<surface name=\"line\">: the polygon has no area (its vertices are collinear), "
              "so it has no front side");
  }
}

}  // namespace
}  // namespace urbanray::mesh
