// A small random box city through build_mesh: camera rays and hemisphere rays from walls,
// every backend against brute force.
#include <gtest/gtest.h>

#include "backend_test.h"
#include "hit_agreement.h"
#include "mesh/mesh.h"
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

INSTANTIATE_TEST_SUITE_P(AllBackends, CityTest, ::testing::ValuesIn(built_backends()),
                         backend_name);

}  // namespace
}  // namespace urbanray::rt::testing
