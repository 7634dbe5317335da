// Rays whose answers are known exactly, against every built backend.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "backend_test.h"
#include "hit_agreement.h"
#include "test_mesh.h"

namespace urbanray::rt::testing {
namespace {

class AnalyticTest : public BackendTest {};

constexpr std::array<Vec2, 4> kUnitSquare = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};

// One unit quad in the plane z = 5, covering [10, 11] x [20, 21], face frame at (10, 20, 5)
// with u east, v north, normal up.
mesh::Mesh unit_quad_mesh() {
  TestMeshBuilder builder;
  const auto face = builder.add_face(make_frame({10, 20, 5}, {1, 0, 0}, {0, 1, 0}));
  builder.add_patch(face, kUnitSquare);
  return builder.take();
}

Ray make_ray(Vec3f origin, Vec3f direction, float t_min = 0.0f, float t_max = kInfinity) {
  return Ray{origin, direction, t_min, t_max};
}

TEST_P(AnalyticTest, RayFromAboveHitsTheFrontAtItsFaceCoordinates) {
  const mesh::Mesh mesh = unit_quad_mesh();
  const auto tracer = make_tracer(mesh);
  const Hit hit = intersect_one(*tracer, make_ray({10.25f, 20.75f, 8.0f}, {0, 0, -1}));
  ASSERT_TRUE(hit.hit());
  EXPECT_EQ(hit.patch_id, 0u);
  EXPECT_EQ(hit.primitive_id, 0u);
  EXPECT_NEAR(hit.distance, 3.0f, 1e-6f);
  EXPECT_NEAR(hit.face_uv_m.x, 0.25, 1e-6);
  EXPECT_NEAR(hit.face_uv_m.y, 0.75, 1e-6);
  EXPECT_TRUE(hit.front);
}

TEST_P(AnalyticTest, RayFromBelowHitsTheBack) {
  const mesh::Mesh mesh = unit_quad_mesh();
  const auto tracer = make_tracer(mesh);
  const Hit hit = intersect_one(*tracer, make_ray({10.5f, 20.125f, 1.0f}, {0, 0, 1}));
  ASSERT_TRUE(hit.hit());
  EXPECT_NEAR(hit.distance, 4.0f, 1e-6f);
  EXPECT_NEAR(hit.face_uv_m.x, 0.5, 1e-6);
  EXPECT_NEAR(hit.face_uv_m.y, 0.125, 1e-6);
  EXPECT_FALSE(hit.front);
}

TEST_P(AnalyticTest, DistanceIsInUnitsOfTheDirectionsLength) {
  const mesh::Mesh mesh = unit_quad_mesh();
  const auto tracer = make_tracer(mesh);
  const Hit hit = intersect_one(*tracer, make_ray({10.5f, 20.5f, 8.0f}, {0, 0, -2}));
  ASSERT_TRUE(hit.hit());
  EXPECT_NEAR(hit.distance, 1.5f, 1e-6f);
  EXPECT_NEAR(hit.face_uv_m.x, 0.5, 1e-6);
  EXPECT_NEAR(hit.face_uv_m.y, 0.5, 1e-6);
}

TEST_P(AnalyticTest, ObliqueRayHitsWhereItCrossesThePlane) {
  const mesh::Mesh mesh = unit_quad_mesh();
  const auto tracer = make_tracer(mesh);
  // From (9.5, 20.5, 7) along (1, 0.25, -2): crosses z = 5 at t = 1, point (10.5, 20.75).
  const Hit hit = intersect_one(*tracer, make_ray({9.5f, 20.5f, 7.0f}, {1.0f, 0.25f, -2.0f}));
  ASSERT_TRUE(hit.hit());
  EXPECT_NEAR(hit.distance, 1.0f, 1e-6f);
  EXPECT_NEAR(hit.face_uv_m.x, 0.5, 1e-6);
  EXPECT_NEAR(hit.face_uv_m.y, 0.75, 1e-6);
  EXPECT_TRUE(hit.front);
}

TEST_P(AnalyticTest, RaysBesideTheQuadOrAwayFromItMiss) {
  const mesh::Mesh mesh = unit_quad_mesh();
  const auto tracer = make_tracer(mesh);
  const std::array<Ray, 5> rays = {
      make_ray({11.5f, 20.5f, 8.0f}, {0, 0, -1}),   // east of it
      make_ray({10.5f, 19.9f, 8.0f}, {0, 0, -1}),   // south of it
      make_ray({9.99f, 21.01f, 8.0f}, {0, 0, -1}),  // beyond the north-west corner
      make_ray({10.5f, 20.5f, 8.0f}, {0, 0, 1}),    // pointing away
      make_ray({10.5f, 20.5f, 8.0f}, {1, 0, 0}),    // parallel to it, above
  };
  for (const Ray& ray : rays) {
    const Hit hit = intersect_one(*tracer, ray);
    EXPECT_FALSE(hit.hit()) << describe(ray, hit);
    EXPECT_EQ(hit.patch_id, kNoPatch);
    EXPECT_EQ(hit.distance, kInfinity);
    EXPECT_FALSE(occluded_one(*tracer, ray));
  }
}

TEST_P(AnalyticTest, HitsOnlyWithinTMinAndTMax) {
  const mesh::Mesh mesh = unit_quad_mesh();
  const auto tracer = make_tracer(mesh);
  // The quad is at t = 3 along this ray.
  const Vec3f origin{10.5f, 20.5f, 8.0f};
  const Vec3f down{0, 0, -1};
  struct Case {
    float t_min, t_max;
    bool hit;
  };
  const std::array<Case, 6> cases = {{{0.0f, 2.9f, false},
                                      {0.0f, 3.1f, true},
                                      {3.1f, kInfinity, false},
                                      {2.9f, kInfinity, true},
                                      {2.9f, 3.1f, true},
                                      {1.0f, 2.0f, false}}};
  for (const Case& c : cases) {
    const Ray ray = make_ray(origin, down, c.t_min, c.t_max);
    EXPECT_EQ(intersect_one(*tracer, ray).hit(), c.hit)
        << "t in [" << c.t_min << ", " << c.t_max << "]";
    EXPECT_EQ(occluded_one(*tracer, ray), c.hit) << "t in [" << c.t_min << ", " << c.t_max << "]";
  }
}

TEST_P(AnalyticTest, ClosestOfStackedQuadsWinsAndTMinSeesPastIt) {
  TestMeshBuilder builder;
  const auto lower = builder.add_face(make_frame({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  const auto upper = builder.add_face(make_frame({0, 0, 2}, {1, 0, 0}, {0, 1, 0}));
  builder.add_patch(lower, kUnitSquare);
  builder.add_patch(upper, kUnitSquare);
  const mesh::Mesh mesh = builder.take();
  const auto tracer = make_tracer(mesh);

  const Hit first = intersect_one(*tracer, make_ray({0.5f, 0.5f, 5.0f}, {0, 0, -1}));
  ASSERT_TRUE(first.hit());
  EXPECT_EQ(first.patch_id, 1u);
  EXPECT_NEAR(first.distance, 3.0f, 1e-6f);

  const Hit second = intersect_one(*tracer, make_ray({0.5f, 0.5f, 5.0f}, {0, 0, -1}, 3.5f));
  ASSERT_TRUE(second.hit());
  EXPECT_EQ(second.patch_id, 0u);
  EXPECT_NEAR(second.distance, 5.0f, 1e-6f);
}

TEST_P(AnalyticTest, TiltedFaceReportsItsOwnCoordinates) {
  // A wall-like face: u along (cos 30, sin 30, 0), v up, normal horizontal, outward.
  const double angle = 30.0 * std::numbers::pi / 180.0;
  const Vec3 u_axis{std::cos(angle), std::sin(angle), 0.0};
  const Vec3 v_axis{0.0, 0.0, 1.0};
  const mesh::FaceFrame frame = make_frame({3, -2, 1}, u_axis, v_axis);
  TestMeshBuilder builder;
  const auto face = builder.add_face(frame, mesh::SurfaceKind::wall);
  const std::array<Vec2, 4> corners = {{{0, 0}, {4, 0}, {4, 3}, {0, 3}}};
  builder.add_patch(face, corners);
  const mesh::Mesh mesh = builder.take();
  const auto tracer = make_tracer(mesh);

  const Vec3 target = frame.to_world({1.5, 2.25});
  const Hit front = intersect_one(
      *tracer, make_ray(to_float(target + frame.normal * 2.0), to_float(-frame.normal)));
  ASSERT_TRUE(front.hit());
  EXPECT_NEAR(front.distance, 2.0f, 1e-5f);
  EXPECT_NEAR(front.face_uv_m.x, 1.5, 1e-5);
  EXPECT_NEAR(front.face_uv_m.y, 2.25, 1e-5);
  EXPECT_TRUE(front.front);

  const Hit back = intersect_one(
      *tracer, make_ray(to_float(target - frame.normal * 0.5), to_float(frame.normal)));
  ASSERT_TRUE(back.hit());
  EXPECT_NEAR(back.distance, 0.5f, 1e-5f);
  EXPECT_NEAR(back.face_uv_m.x, 1.5, 1e-5);
  EXPECT_NEAR(back.face_uv_m.y, 2.25, 1e-5);
  EXPECT_FALSE(back.front);
}

TEST_P(AnalyticTest, TrianglePrimitiveCoversOnlyItsHalf) {
  // The triangle (0,0), (1,0), (0,1) of the unit square, stored as a quad with v3 == v2.
  TestMeshBuilder builder;
  const auto face = builder.add_face(make_frame({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  const std::array<Vec2, 3> triangle = {{{0, 0}, {1, 0}, {0, 1}}};
  builder.add_patch(face, triangle);
  const mesh::Mesh mesh = builder.take();
  ASSERT_EQ(mesh.primitives[0][2], mesh.primitives[0][3]);
  const auto tracer = make_tracer(mesh);

  EXPECT_TRUE(intersect_one(*tracer, make_ray({0.3f, 0.3f, 1.0f}, {0, 0, -1})).hit());
  EXPECT_FALSE(intersect_one(*tracer, make_ray({0.7f, 0.7f, 1.0f}, {0, 0, -1})).hit());
  EXPECT_TRUE(occluded_one(*tracer, make_ray({0.1f, 0.8f, 1.0f}, {0, 0, -1})));
  EXPECT_FALSE(occluded_one(*tracer, make_ray({0.8f, 0.3f, 1.0f}, {0, 0, -1})));
}

TEST_P(AnalyticTest, GridCellsMapToTheirPatches) {
  // A 3 x 2 grid of 2 m cells on a face whose frame is offset and rotated about z by 90 deg:
  // u north, v west.
  TestMeshBuilder builder;
  const auto face = builder.add_face(make_frame({100, 50, 10}, {0, 1, 0}, {-1, 0, 0}));
  const auto first = builder.add_grid(face, 3, 2, 2.0);
  const mesh::Mesh mesh = builder.take();
  const auto tracer = make_tracer(mesh);

  for (std::uint32_t row = 0; row < 2; ++row) {
    for (std::uint32_t column = 0; column < 3; ++column) {
      const Vec2 uv{2.0 * column + 0.7, 2.0 * row + 1.6};
      const Vec3 point = mesh.faces[face].frame.to_world(uv);
      const Hit hit = intersect_one(*tracer, make_ray(to_float(point + Vec3{0, 0, 4}), {0, 0, -1}));
      ASSERT_TRUE(hit.hit());
      const std::uint32_t expected = first + row * 3 + column;
      EXPECT_EQ(hit.patch_id, expected);
      EXPECT_EQ(hit.primitive_id, expected);
      EXPECT_NEAR(hit.face_uv_m.x, uv.x, 1e-5);
      EXPECT_NEAR(hit.face_uv_m.y, uv.y, 1e-5);
      EXPECT_TRUE(hit.front);
    }
  }
}

TEST_P(AnalyticTest, EmptyMeshAndEmptyBatch) {
  const mesh::Mesh empty;
  const auto tracer = make_tracer(empty);
  const Ray ray = make_ray({0, 0, 1}, {0, 0, -1});
  EXPECT_FALSE(intersect_one(*tracer, ray).hit());
  EXPECT_FALSE(occluded_one(*tracer, ray));

  const mesh::Mesh mesh = unit_quad_mesh();
  const auto quad_tracer = make_tracer(mesh);
  EXPECT_TRUE(intersect_all(*quad_tracer, {}).empty());
  EXPECT_TRUE(occluded_all(*quad_tracer, {}).empty());
}

TEST_P(AnalyticTest, BatchesOfEverySizeGiveTheSameAnswerAsSingleRays) {
  // Sizes around the packet (16) and block (256) boundaries; every third ray misses.
  const mesh::Mesh mesh = unit_quad_mesh();
  const auto tracer = make_tracer(mesh);
  for (const std::size_t size : {1u, 15u, 16u, 17u, 255u, 256u, 257u, 1000u}) {
    std::vector<Ray> rays;
    for (std::size_t i = 0; i < size; ++i) {
      const float x = 10.0f + 0.001f * static_cast<float>(i % 997);
      const float y = i % 3 == 2 ? 22.0f : 20.5f;
      rays.push_back(make_ray({x, y, 8.0f}, {0, 0, -1}));
    }
    for (const Coherence coherence : {Coherence::coherent, Coherence::incoherent}) {
      const std::vector<Hit> hits = intersect_all(*tracer, rays, coherence);
      const std::vector<std::uint8_t> occluded = occluded_all(*tracer, rays, coherence);
      ASSERT_EQ(hits.size(), size);
      for (std::size_t i = 0; i < size; ++i) {
        const bool expected = i % 3 != 2;
        ASSERT_EQ(hits[i].hit(), expected) << "ray " << i << " of " << size;
        ASSERT_EQ(occluded[i], expected ? 1 : 0) << "ray " << i << " of " << size;
        if (expected) {
          EXPECT_NEAR(hits[i].face_uv_m.x, rays[i].origin.x - 10.0f, 1e-5);
          EXPECT_NEAR(hits[i].distance, 3.0f, 1e-6f);
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, AnalyticTest, ::testing::ValuesIn(built_backends()),
                         backend_name);

}  // namespace
}  // namespace urbanray::rt::testing
