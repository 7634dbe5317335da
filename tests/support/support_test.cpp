// The test and benchmark helpers themselves: the random city's promises and the rays'
// geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "materials/material_catalog.h"
#include "support/random.h"
#include "support/random_city.h"
#include "support/ray_generators.h"

namespace urbanray::support {
namespace {

double signed_area(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i)
    twice += cross(ring[i], ring[(i + 1) % ring.size()]);
  return 0.5 * twice;
}

TEST(Random, MapsTheTop53BitsOfMt19937_64) {
  // The first output of std::mt19937_64 seeded 5489 is 14514284786278117030 (its default
  // seed; the standard fixes the engine bit for bit).
  Random random(5489);
  EXPECT_EQ(random.uniform(), static_cast<double>(14514284786278117030ull >> 11) * 0x1.0p-53);
  for (int i = 0; i < 1000; ++i) {
    const double u = random.uniform(2.0, 3.0);
    EXPECT_GE(u, 2.0);
    EXPECT_LT(u, 3.0);
    EXPECT_LT(random.index(7), 7u);
  }
}

TEST(RandomBoxCity, BoxesWithinTheirRangesHalfRotatedCounterClockwise) {
  const scene::Scene city = make_random_box_city(200, 42, 5.0);
  const auto& catalog = materials::MaterialCatalog::builtin();
  ASSERT_EQ(city.buildings.size(), 200u);
  ASSERT_TRUE(city.ground.has_value());
  EXPECT_EQ(city.ground->material, catalog.default_ground());
  EXPECT_EQ(city.settings.patch_size_m, 5.0);
  EXPECT_EQ(city.settings.seed, 42u);
  for (std::size_t i = 0; i < city.buildings.size(); ++i) {
    const scene::Building& building = city.buildings[i];
    EXPECT_EQ(building.id, static_cast<int>(i + 1));
    ASSERT_EQ(building.footprint_m.size(), 4u);
    const double length_m = length(building.footprint_m[1] - building.footprint_m[0]);
    const double width_m = length(building.footprint_m[2] - building.footprint_m[1]);
    EXPECT_TRUE(length_m >= 5.0 - 1e-9 && length_m <= 60.0 + 1e-9) << length_m;
    EXPECT_TRUE(width_m >= 5.0 - 1e-9 && width_m <= 60.0 + 1e-9) << width_m;
    EXPECT_NEAR(signed_area(building.footprint_m), length_m * width_m, 1e-6);  // CCW box
    EXPECT_TRUE(building.height_m >= 5.0 && building.height_m <= 150.0);
    EXPECT_EQ(building.base_height_m, 0.0);
    EXPECT_EQ(building.wall_material, catalog.default_wall());
    EXPECT_EQ(building.roof_material, catalog.default_roof());
    // The first edge runs along the roof's u axis.
    const Vec2 edge = building.footprint_m[1] - building.footprint_m[0];
    EXPECT_NEAR(std::atan2(edge.y, edge.x) * 180.0 / std::numbers::pi, building.roof_u_axis_deg,
                1e-9);
    if (i % 2 == 0) {
      EXPECT_EQ(building.roof_u_axis_deg, 0.0);
    } else {
      EXPECT_TRUE(building.roof_u_axis_deg >= 0.0 && building.roof_u_axis_deg < 90.0);
    }
  }
}

TEST(RandomBoxCity, CoversAboutThirtyPercentOfTheGround) {
  const scene::Scene city = make_random_box_city(2000, 3, 5.0);
  double footprint_area_m2 = 0.0;
  for (const scene::Building& building : city.buildings) {
    footprint_area_m2 += signed_area(building.footprint_m);
  }
  const double ground_area_m2 =
      (city.ground->x1_m - city.ground->x0_m) * (city.ground->y1_m - city.ground->y0_m);
  // Footprint areas summed (overlaps counted twice): the mean box covers 32.5^2 m2, so the
  // sum over 2000 boxes is within a few percent of 30% of the ground.
  EXPECT_NEAR(footprint_area_m2 / ground_area_m2, 0.3, 0.02);
  EXPECT_NEAR(city.ground->x0_m, -city.ground->x1_m, 1e-9);
}

TEST(RandomBoxCity, SameSeedSameCityOtherSeedOtherCity) {
  const scene::Scene a = make_random_box_city(50, 9, 1.0);
  const scene::Scene b = make_random_box_city(50, 9, 1.0);
  const scene::Scene c = make_random_box_city(50, 10, 1.0);
  for (std::size_t i = 0; i < a.buildings.size(); ++i) {
    EXPECT_EQ(a.buildings[i].footprint_m, b.buildings[i].footprint_m);
    EXPECT_EQ(a.buildings[i].height_m, b.buildings[i].height_m);
  }
  EXPECT_NE(a.buildings[0].footprint_m, c.buildings[0].footprint_m);
}

TEST(CameraRays, PixelCentresThroughAPinholeInFourByFourTiles) {
  // Looking east with a 90 degree field of view: the top-left pixel centre of a 4 x 4 image
  // is at (-0.75, 0.75) of the image plane at distance 1; left is north, up is up.
  const std::vector<rt::Ray> rays = camera_rays({1, 2, 3}, {11, 2, 3}, 4, 4, 90.0);
  ASSERT_EQ(rays.size(), 16u);
  const Vec3 expected = normalize(Vec3{1.0, 0.75, 0.75});
  EXPECT_NEAR(rays[0].direction.x, expected.x, 1e-6);
  EXPECT_NEAR(rays[0].direction.y, expected.y, 1e-6);
  EXPECT_NEAR(rays[0].direction.z, expected.z, 1e-6);
  EXPECT_EQ(rays[0].origin, (Vec3f{1, 2, 3}));
  // Pixel (3, 1): second row, last column of the tile.
  const Vec3 pixel_3_1 = normalize(Vec3{1.0, -0.75, 0.25});
  EXPECT_NEAR(rays[7].direction.y, pixel_3_1.y, 1e-6);
  EXPECT_NEAR(rays[7].direction.z, pixel_3_1.z, 1e-6);
  for (const rt::Ray& ray : rays) {
    EXPECT_NEAR(length(to_double(ray.direction)), 1.0, 1e-6);
    EXPECT_EQ(ray.t_min, 0.0f);
    EXPECT_EQ(ray.t_max, rt::kInfinity);
  }
}

TEST(CameraRays, PartialTilesAtTheEdges) {
  // 6 x 5 pixels: tiles (0,0) 4x4, (4,0) 2x4, (0,4) 4x1, (4,4) 2x1.
  const std::vector<rt::Ray> rays = camera_rays({0, 0, 0}, {1, 0, 0}, 6, 5, 60.0);
  ASSERT_EQ(rays.size(), 30u);
  const std::vector<rt::Ray> row = camera_rays({0, 0, 0}, {1, 0, 0}, 6, 5, 60.0);
  // Pixel (4, 0) starts the second tile; pixel (0, 4) the third; pixel (4, 4) the last.
  // Looking along +x, a direction is proportional to (1, -horizontal, vertical): pixels of
  // one row share z / x, pixels of one column share y / x.
  const auto horizontal = [&](std::size_t i) { return rays[i].direction.y / rays[i].direction.x; };
  const auto vertical = [&](std::size_t i) { return rays[i].direction.z / rays[i].direction.x; };
  EXPECT_NEAR(vertical(16), vertical(0), 1e-6);       // row 0
  EXPECT_NEAR(horizontal(24), horizontal(0), 1e-6);   // column 0
  EXPECT_NEAR(horizontal(28), horizontal(16), 1e-6);  // column 4
  EXPECT_NEAR(vertical(28), vertical(24), 1e-6);      // row 4
  EXPECT_LT(horizontal(16), horizontal(3));           // column 4 is right of column 3
  EXPECT_LT(vertical(24), vertical(12));              // row 4 is below row 3
  EXPECT_EQ(row[29].direction, rays[29].direction);   // deterministic
}

// A wall face 4 m long and 3 m high, normal -y, as two full patches (one quad each), and a
// roof patch that must never be chosen.
mesh::Mesh wall_mesh() {
  mesh::Mesh m;
  mesh::Face wall;
  wall.id = 0;
  wall.kind = mesh::SurfaceKind::wall;
  wall.frame = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
  wall.extent_m = {4, 3};
  mesh::Face roof;
  roof.id = 1;
  roof.kind = mesh::SurfaceKind::roof;
  roof.frame = {{0, 0, 3}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {wall, roof};
  m.vertices = {{0, 0, 0}, {2, 0, 0}, {4, 0, 0}, {0, 0, 3}, {2, 0, 3},
                {4, 0, 3}, {0, 0, 3}, {4, 0, 3}, {4, 5, 3}, {0, 5, 3}};
  m.primitives = {{0, 1, 4, 3}, {1, 2, 5, 4}, {6, 7, 8, 9}};
  m.primitive_patch = {0, 1, 2};
  for (std::uint32_t i = 0; i < 3; ++i) {
    mesh::Patch patch;
    patch.id = i;
    patch.face_id = i < 2 ? 0 : 1;
    patch.kind = i < 2 ? mesh::SurfaceKind::wall : mesh::SurfaceKind::roof;
    patch.first_primitive = i;
    patch.primitive_count = 1;
    m.patches.push_back(patch);
  }
  return m;
}

TEST(HemisphereRaysFromWalls, StartOnWallsCosineWeightedAboutTheNormal) {
  const mesh::Mesh mesh = wall_mesh();
  constexpr std::size_t kCount = 40000;
  const std::vector<rt::Ray> rays = hemisphere_rays_from_walls(mesh, kCount, 1);
  ASSERT_EQ(rays.size(), kCount);
  double cosine_sum = 0.0;
  double cosine_squared_sum = 0.0;
  double x_sum = 0.0;
  for (const rt::Ray& ray : rays) {
    EXPECT_EQ(ray.origin.y, 0.0f);  // on the wall, never on the roof
    EXPECT_TRUE(ray.origin.x >= 0.0f && ray.origin.x <= 4.0f && ray.origin.z >= 0.0f &&
                ray.origin.z <= 3.0f);
    EXPECT_NEAR(length(to_double(ray.direction)), 1.0, 1e-6);
    const double cosine = -ray.direction.y;
    EXPECT_GE(cosine, 0.0);
    cosine_sum += cosine;
    cosine_squared_sum += cosine * cosine;
    x_sum += ray.origin.x;
    EXPECT_EQ(ray.t_min, kWallRayTMin);
    EXPECT_EQ(ray.t_max, rt::kInfinity);
  }
  // Cosine-weighted: E[cos] = 2/3, E[cos^2] = 1/2; uniform points: E[x] = 2 m. Tolerances
  // are about five standard errors.
  const auto n = static_cast<double>(kCount);
  EXPECT_NEAR(cosine_sum / n, 2.0 / 3.0, 5.0 * std::sqrt(1.0 / 18.0 / n));
  EXPECT_NEAR(cosine_squared_sum / n, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(x_sum / n, 2.0, 5.0 * std::sqrt(16.0 / 12.0 / n));

  const std::vector<rt::Ray> again = hemisphere_rays_from_walls(mesh, 10, 1);
  EXPECT_EQ(again[9].direction, rays[9].direction);
}

}  // namespace
}  // namespace urbanray::support
