// A small random box city through build_mesh: camera rays and hemisphere rays from walls,
// every backend against brute force.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "backend_test.h"
#include "hit_agreement.h"
#include "mesh/mesh.h"
#include "rt/traced_geometry.h"
#include "support/random_city.h"
#include "support/ray_generators.h"

namespace urbanray::rt::testing {
namespace {

class CityTest : public BackendTest {};

TEST_P(CityTest, CameraAndWallRaysAgreeWithBruteForce) {
  for (const std::uint64_t seed : {5u, 6u}) {
    const scene::Scene scene = support::make_random_box_city(6, seed, 5.0);
    const mesh::Mesh mesh = mesh::build_mesh(scene);
    const auto tracer = make_tracer(mesh);
    const double half_side_m = scene.ground->x1_m;

    const std::vector<Ray> camera = support::camera_rays(
        {-1.2 * half_side_m, -0.9 * half_side_m, 0.6 * half_side_m}, {0, 0, 10}, 64, 48, 60.0);
    const AgreementReport camera_report =
        expect_agreement(*tracer, mesh, camera, Coherence::coherent);
    // The camera looks down at the city: nearly every pixel sees the ground or a building.
    EXPECT_GT(camera_report.same, camera.size() / 2);

    const std::vector<Ray> walls = support::hemisphere_rays_from_walls(mesh, 4000, seed);
    const std::vector<Hit> hits = intersect_all(*tracer, walls);
    for (std::size_t i = 0; i < walls.size(); ++i) {
      if (hits[i].hit()) {
        EXPECT_GE(hits[i].distance, support::kWallRayTMin);
      }
    }
    expect_agreement(*tracer, mesh, walls, Coherence::incoherent);
  }
}

// Hits of the merged primitives carry a merged primitive's id: for the comparison, the mesh
// primitive of the hit's patch nearest the ray (whole cells have exactly one).
void as_mesh_primitives(const mesh::Mesh& mesh, std::span<const Ray> rays, std::vector<Hit>& hits) {
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (!hits[i].hit()) continue;
    const mesh::Patch& patch = mesh.patches[hits[i].patch_id];
    std::uint32_t best = patch.first_primitive;
    double best_distance = distance_to_primitive_edges(mesh, rays[i], best);
    for (std::uint32_t k = 1; k < patch.primitive_count; ++k) {
      const double d = distance_to_primitive_edges(mesh, rays[i], patch.first_primitive + k);
      if (d < best_distance) {
        best_distance = d;
        best = patch.first_primitive + k;
      }
    }
    hits[i].primitive_id = best;
  }
}

// The merged primitives (rt/traced_geometry.h) report the patch, distance, face (u, v) and
// side the mesh's own primitives do, up to the ties of edges and float rounding.
TEST_P(CityTest, MergedPrimitivesHitTheSamePatchesAsTheMeshs) {
  for (const std::uint64_t seed : {5u, 6u}) {
    const scene::Scene scene = support::make_random_box_city(6, seed, 5.0);
    const mesh::Mesh mesh = mesh::build_mesh(scene);
    const auto merged = make_ray_tracer(GetParam(), mesh, PrimitiveSet::merged);
    const auto reference = make_ray_tracer("brute_force", mesh);
    const double half_side_m = scene.ground->x1_m;
    const std::vector<Ray> camera = support::camera_rays(
        {-1.2 * half_side_m, -0.9 * half_side_m, 0.6 * half_side_m}, {0, 0, 10}, 64, 48, 60.0);
    const std::vector<Ray> walls = support::hemisphere_rays_from_walls(mesh, 4000, seed);
    for (const auto& [rays, coherence] :
         {std::pair{&camera, Coherence::coherent}, {&walls, Coherence::incoherent}}) {
      const std::vector<Hit> expected = intersect_all(*reference, *rays);
      std::vector<Hit> hits = intersect_all(*merged, *rays, coherence);
      as_mesh_primitives(mesh, *rays, hits);
      const AgreementReport report = compare_hits(mesh, *rays, expected, hits);
      EXPECT_EQ(report.mismatches, 0u) << summary(report);
      EXPECT_LE(static_cast<double>(report.ties),
                kMaxTieFraction * static_cast<double>(rays->size()))
          << summary(report);
      std::size_t compared = 0;
      for (std::size_t i = 0; i < rays->size(); ++i) {
        if (!expected[i].hit() || !hits[i].hit() || expected[i].patch_id != hits[i].patch_id)
          continue;
        ++compared;
        // Float distances of rays up to a few hundred metres: well under a millimetre.
        EXPECT_NEAR(hits[i].face_uv_m.x, expected[i].face_uv_m.x, 1e-3);
        EXPECT_NEAR(hits[i].face_uv_m.y, expected[i].face_uv_m.y, 1e-3);
        EXPECT_EQ(hits[i].front, expected[i].front);
      }
      EXPECT_GT(compared, rays->size() / 3);
      // Occlusion agrees with the closest hit.
      const std::vector<std::uint8_t> occluded = occluded_all(*merged, *rays, coherence);
      std::size_t disagreements = 0;
      for (std::size_t i = 0; i < rays->size(); ++i)
        disagreements += (occluded[i] == 1) != expected[i].hit() ? 1 : 0;
      EXPECT_LE(static_cast<double>(disagreements),
                kMaxTieFraction * static_cast<double>(rays->size()));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, CityTest, ::testing::ValuesIn(built_backends()),
                         backend_name);

}  // namespace
}  // namespace urbanray::rt::testing
