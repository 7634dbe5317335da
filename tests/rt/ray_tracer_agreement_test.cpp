// Every backend against the brute-force reference, hit for hit: random scenes and rays, rays
// at shared edges and vertices, grazing rays and rays that start on a surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <vector>

#include "backend_test.h"
#include "hit_agreement.h"
#include "random_scene.h"
#include "rt/brute_force_ray_tracer.h"
#include "test_mesh.h"

namespace urbanray::rt::testing {
namespace {

class AgreementTest : public BackendTest {};

// A ray from `from` that reaches `to` at t = 1.
Ray ray_between(const Vec3& from, const Vec3& to, float t_min = 0.0f) {
  return Ray{to_float(from), to_float(to - from), t_min, kInfinity};
}

TEST_P(AgreementTest, RandomScenesAndRays) {
  std::size_t hits = 0;
  std::size_t rays_traced = 0;
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const mesh::Mesh mesh = make_random_primitive_mesh(seed, 300);
    const auto tracer = make_tracer(mesh);
    const std::vector<Ray> rays = make_random_rays(mesh, 1000 + seed, 5000);
    expect_agreement(*tracer, mesh, rays);
    for (const Hit& hit : intersect_all(*tracer, rays)) hits += hit.hit() ? 1 : 0;
    rays_traced += rays.size();
  }
  // The rays are aimed so that the test sees plenty of hits and misses alike.
  EXPECT_GT(hits, rays_traced / 4);
  EXPECT_LT(hits, 3 * rays_traced / 4);
}

// Rays aimed exactly at the vertices and edges shared by the quads of a watertight grid.
// Brute force (double precision, inclusive edges) never lets one through. Embree's default
// (non-robust) quad test is Moller-Trumbore in float, which is not watertight: a ray through
// a shared vertex or edge can miss all the quads around it (measured: ~4% of the rays at
// vertices, ~1% at edges). RTC_SCENE_FLAG_ROBUST would close those cracks at 20-30% of
// Embree's speed here, so the backend goes without it and the test bounds the leak instead;
// every leak must be a genuine tie (the ray passes at an edge).
TEST_P(AgreementTest, RaysAtSharedEdgesAndVerticesOfAWatertightGridHitIt) {
  const bool watertight = GetParam() == "brute_force";
  constexpr double kMaxVertexLeakFraction = 0.08;
  constexpr double kMaxEdgeLeakFraction = 0.02;
  std::size_t vertex_rays = 0;
  std::size_t vertex_leaks = 0;
  std::size_t edge_rays = 0;
  std::size_t edge_leaks = 0;
  support::Random random(7);
  for (int trial = 0; trial < 10; ++trial) {
    // A 6 x 6 grid of 0.75 m cells, sharing vertices, on a randomly placed and tilted face.
    const Vec3 normal = random_unit_vector(random);
    const Vec3 helper = std::abs(normal.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
    const Vec3 u_axis = normalize(cross(helper, normal));
    const mesh::FaceFrame frame =
        make_frame({random.uniform(-50, 50), random.uniform(-50, 50), random.uniform(-50, 50)},
                   u_axis, cross(normal, u_axis));
    constexpr std::uint32_t kCells = 6;
    constexpr double kCell_m = 0.75;
    TestMeshBuilder builder;
    builder.add_grid(builder.add_face(frame), kCells, kCells, kCell_m);
    const mesh::Mesh mesh = builder.take();
    const auto tracer = make_tracer(mesh);

    // Targets: every interior vertex, and random points on every interior edge.
    struct Target {
      Vec2 uv;
      bool vertex;
    };
    std::vector<Target> targets;
    for (std::uint32_t j = 1; j < kCells; ++j) {
      for (std::uint32_t i = 1; i < kCells; ++i)
        targets.push_back({{i * kCell_m, j * kCell_m}, true});
      for (std::uint32_t i = 0; i < kCells; ++i) {
        targets.push_back({{(i + random.uniform()) * kCell_m, j * kCell_m}, false});
        targets.push_back({{j * kCell_m, (i + random.uniform()) * kCell_m}, false});
      }
    }
    std::vector<Ray> rays;
    std::vector<Target> ray_targets;
    for (const Target& target : targets) {
      for (const double side : {1.0, -1.0}) {  // from the front and from the back
        Vec3 offset = random_unit_vector(random);
        if (dot(offset, frame.normal) * side < 0.2) offset = frame.normal * side;
        const Vec3 point = frame.to_world(target.uv);
        rays.push_back(ray_between(point + offset * random.uniform(0.5, 10.0), point));
        ray_targets.push_back(target);
      }
    }
    const std::vector<Hit> hits = intersect_all(*tracer, rays);
    const std::vector<std::uint8_t> occluded = occluded_all(*tracer, rays);
    const BruteForceRayTracer reference(mesh);
    const std::vector<Hit> expected = intersect_all(reference, rays);
    for (std::size_t k = 0; k < rays.size(); ++k) {
      const Target& target = ray_targets[k];
      ++(target.vertex ? vertex_rays : edge_rays);
      EXPECT_EQ(occluded[k], hits[k].hit() ? 1 : 0);
      if (!hits[k].hit()) {
        ++(target.vertex ? vertex_leaks : edge_leaks);
        EXPECT_FALSE(watertight) << "fell through: " << describe(rays[k], hits[k]);
        EXPECT_EQ(compare_hit(mesh, rays[k], expected[k], hits[k]), Agreement::tie_edge)
            << describe(rays[k], hits[k]);
        continue;
      }
      EXPECT_NEAR(hits[k].distance, 1.0f, 1e-4f);
      // The hit patch is one of the cells meeting at the target.
      const mesh::PatchCell& cell = mesh.patches[hits[k].patch_id].cell;
      EXPECT_TRUE(target.uv.x >= cell.min_m.x - 1e-4 && target.uv.x <= cell.max_m.x + 1e-4 &&
                  target.uv.y >= cell.min_m.y - 1e-4 && target.uv.y <= cell.max_m.y + 1e-4)
          << describe(rays[k], hits[k]);
      EXPECT_NEAR(hits[k].face_uv_m.x, target.uv.x, 1e-4);
      EXPECT_NEAR(hits[k].face_uv_m.y, target.uv.y, 1e-4);
    }
    const AgreementReport report = compare_hits(mesh, rays, expected, hits);
    EXPECT_EQ(report.mismatches, 0u) << summary(report);
  }
  std::cout << "[ " << GetParam() << " ] rays through shared vertices: " << vertex_leaks << " of "
            << vertex_rays << " fell through; through shared edges: " << edge_leaks << " of "
            << edge_rays << "\n";
  EXPECT_LE(static_cast<double>(vertex_leaks),
            kMaxVertexLeakFraction * static_cast<double>(vertex_rays));
  EXPECT_LE(static_cast<double>(edge_leaks), kMaxEdgeLeakFraction * static_cast<double>(edge_rays));
}

TEST_P(AgreementTest, GrazingRaysParallelToAQuadPassOverIt) {
  // A 4 m floor quad at z = 0 and a wall quad at x = 6 facing it (normal -x).
  TestMeshBuilder builder;
  const auto floor = builder.add_face(make_frame({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  const auto wall = builder.add_face(make_frame({6, 4, -2}, {0, -1, 0}, {0, 0, 1}));
  const std::array<Vec2, 4> floor_corners = {{{0, 0}, {4, 0}, {4, 4}, {0, 4}}};
  const std::array<Vec2, 4> wall_corners = {{{0, 0}, {4, 0}, {4, 4}, {0, 4}}};
  builder.add_patch(floor, floor_corners);
  const auto wall_patch = builder.add_patch(wall, wall_corners);
  const mesh::Mesh mesh = builder.take();
  const auto tracer = make_tracer(mesh);

  support::Random random(11);
  std::vector<Ray> in_plane;
  for (int i = 0; i < 200; ++i) {
    const float y = static_cast<float>(random.uniform(0.2, 3.8));
    // Just above and just below the floor, parallel to it: over the floor, onto the wall.
    for (const float z : {1e-3f, -1e-3f, 1e-5f}) {
      const Ray ray{{-1.0f, y, z}, {1.0f, 0.0f, 0.0f}, 0.0f, kInfinity};
      const Hit hit = intersect_one(*tracer, ray);
      ASSERT_TRUE(hit.hit()) << describe(ray, hit);
      EXPECT_EQ(hit.patch_id, wall_patch) << describe(ray, hit);
      EXPECT_NEAR(hit.distance, 7.0f, 1e-5f);
      EXPECT_TRUE(hit.front);
    }
    // In the floor's plane: edge-on, a genuine tie; the backends may only disagree as such.
    in_plane.push_back(Ray{{-1.0f, y, 0.0f}, {1.0f, 0.0f, 0.0f}, 0.0f, kInfinity});
    const double angle = random.uniform(-1.0, 1.0);
    in_plane.push_back(
        Ray{{2.0f, y, 0.0f},
            {static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)), 0.0f},
            0.0f,
            kInfinity});
  }
  const BruteForceRayTracer reference(mesh);
  const AgreementReport report = compare_hits(mesh, in_plane, intersect_all(reference, in_plane),
                                              intersect_all(*tracer, in_plane));
  EXPECT_EQ(report.mismatches, 0u) << summary(report);
}

TEST_P(AgreementTest, RaysStartingOnASurfaceSkipItAndHitWhatIsBeyond) {
  // A tilted 8 x 8 grid floor away from the origin and a large parallel ceiling 3 m above it
  // (along the floor's normal), facing it.
  const Vec3 normal = normalize(Vec3{0.3, -0.2, 1.0});
  const Vec3 u_axis = normalize(cross(Vec3{0, 0, 1}, normal));
  const Vec3 v_axis = cross(normal, u_axis);
  const Vec3 floor_origin{37.3, -12.1, 4.7};
  TestMeshBuilder builder;
  const auto floor = builder.add_face(make_frame(floor_origin, u_axis, v_axis));
  builder.add_grid(floor, 8, 8, 1.0);
  const auto floor_primitives = static_cast<std::uint32_t>(builder.mesh().primitives.size());
  // The ceiling's front faces down: its u axis is the floor's v, its v the floor's u.
  const auto ceiling = builder.add_face(
      make_frame(floor_origin + normal * 3.0 - u_axis * 12.0 - v_axis * 12.0, v_axis, u_axis));
  builder.add_grid(ceiling, 4, 4, 8.0);
  const mesh::Mesh mesh = builder.take();
  const auto tracer = make_tracer(mesh);

  support::Random random(13);
  std::vector<Ray> rays;
  for (int i = 0; i < 2000; ++i) {
    const auto primitive = static_cast<std::uint32_t>(random.index(floor_primitives));
    const Vec3 origin = random_point_on_primitive(mesh, primitive, random);
    Vec3 direction = random_unit_vector(random);
    // Keep clear of grazing directions, where a float origin a rounding error off the plane
    // could geometrically cross it again beyond t_min.
    if (std::abs(dot(direction, normal)) < 0.3) direction = direction + normal * 0.6;
    rays.push_back(Ray{to_float(origin), to_float(direction), 1e-4f, kInfinity});
  }
  const std::vector<Hit> hits = intersect_all(*tracer, rays);
  const std::vector<std::uint8_t> occluded = occluded_all(*tracer, rays);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const bool up = dot(to_double(rays[k].direction), normal) > 0.0;
    if (up) {
      ASSERT_TRUE(hits[k].hit()) << describe(rays[k], hits[k]);
      EXPECT_GE(hits[k].primitive_id, floor_primitives) << "hit the floor it started on";
      EXPECT_EQ(mesh.patches[hits[k].patch_id].face_id, ceiling);
      EXPECT_TRUE(hits[k].front);
      EXPECT_EQ(occluded[k], 1);
    } else {
      EXPECT_FALSE(hits[k].hit()) << "hit the floor it started on: " << describe(rays[k], hits[k]);
      EXPECT_EQ(occluded[k], 0);
    }
  }
  expect_agreement(*tracer, mesh, rays);
}

TEST_P(AgreementTest, RaysStartingOnRandomPrimitivesDoNotHitThemselves) {
  const mesh::Mesh mesh = make_random_primitive_mesh(21, 300);
  const auto tracer = make_tracer(mesh);
  support::Random random(22);
  std::vector<Ray> rays;
  std::vector<std::uint32_t> sources;
  for (int i = 0; i < 4000; ++i) {
    const auto primitive = static_cast<std::uint32_t>(random.index(mesh.primitives.size()));
    const Vec3 origin = random_point_on_primitive(mesh, primitive, random);
    const Vec3 normal = mesh.face_of_patch(mesh.primitive_patch[primitive]).frame.normal;
    Vec3 direction = random_unit_vector(random);
    if (std::abs(dot(direction, normal)) < 0.3) direction = direction + normal * 0.6;
    rays.push_back(Ray{to_float(origin), to_float(direction), 1e-4f, kInfinity});
    sources.push_back(primitive);
  }
  const std::vector<Hit> hits = intersect_all(*tracer, rays);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    EXPECT_NE(hits[k].primitive_id, sources[k]) << describe(rays[k], hits[k]);
  }
  expect_agreement(*tracer, mesh, rays);
}

INSTANTIATE_TEST_SUITE_P(AllBackends, AgreementTest, ::testing::ValuesIn(built_backends()),
                         backend_name);

}  // namespace
}  // namespace urbanray::rt::testing
