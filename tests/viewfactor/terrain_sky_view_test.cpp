// The sky view factor of a sloping ground: a terrain that is one plane tilted by beta sees
// the sky hemisphere less the part below the horizon, F_sky = (1 + cos beta) / 2 (the view
// factor of a tilted surface to the sky: Liu and Jordan 1963; Duffie and Beckman, Solar
// Engineering of Thermal Processes, 4th ed., sec. 2.15) - rays leaving below the horizon count
// as ground beyond the domain. The plane comes as a grid of triangles, which the mesh merges
// into one face.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/mesh.h"
#include "scene/terrain.h"
#include "view_factor_scenes.h"
#include "viewfactor/view_factors.h"

namespace urbanray::viewfactor {
namespace {

TEST(TerrainSkyView, ASlopeSeesTheSkyAboveItsOwnPlane) {
  constexpr double kSlope = 0.5;  // beta = atan(0.5), 26.6 degrees
  constexpr int kCells = 4;
  constexpr double kCell_m = 5.0;
  std::vector<Vec3> vertices;
  for (int j = 0; j <= kCells; ++j) {
    for (int i = 0; i <= kCells; ++i) {
      vertices.push_back({i * kCell_m, j * kCell_m, kSlope * i * kCell_m});
    }
  }
  std::vector<scene::Terrain::Triangle> triangles;
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells; ++i) {
      const auto sw = static_cast<std::uint32_t>(j * (kCells + 1) + i);
      triangles.push_back({sw, sw + 1, sw + kCells + 2});
      triangles.push_back({sw, sw + kCells + 2, sw + kCells + 1});
    }
  }
  scene::Scene scene = testing::scene_of({}, 2.0);
  scene::Ground ground;
  ground.x1_m = ground.y1_m = kCells * kCell_m;
  ground.terrain = std::make_shared<scene::Terrain>(vertices, triangles, "test slope");
  scene.ground = ground;

  const testing::Prepared prepared = testing::prepare(scene);
  ASSERT_EQ(prepared.mesh->faces.size(), 1u);  // 32 triangles, one plane
  const ViewFactors vf =
      compute_view_factors(*prepared.mesh, prepared.elements, *prepared.tracer, {}, 11);
  std::vector<std::uint32_t> all(prepared.elements.elements.size());
  for (std::uint32_t e = 0; e < all.size(); ++e) all[e] = e;
  const testing::GroupEstimate sky = testing::group_sky_view(vf, prepared.elements, all);
  const double expected = 0.5 * (1.0 + 1.0 / std::sqrt(1.0 + kSlope * kSlope));
  EXPECT_NEAR(sky.mean, expected, 4.0 * sky.stderr_ + 1e-12) << "standard error " << sky.stderr_;
}

}  // namespace
}  // namespace urbanray::viewfactor
