// The sun's mirror rays (viewfactor/specular_sun.h) against geometric optics: a vertical
// mirror standing on open ground shows the ground a second sun, so the ground it reflects
// onto receives rho_s DNI sin(elevation) - the direct beam's own irradiance on level ground -
// over exactly the strip the mirror's image of the sun covers, and nothing elsewhere; and the
// power sent on equals the power the mirror reflects.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "materials/material_catalog.h"
#include "materials/material_properties.h"
#include "view_factor_scenes.h"
#include "viewfactor/sample_points.h"
#include "viewfactor/specular_sun.h"

namespace urbanray::viewfactor {
namespace {

using testing::surface;

constexpr double kElevation_deg = 40.0;

// Ground 40 m x 40 m (x in [-20, 20], y in [-30, 10]) facing up; a 10 m x 10 m mirror in the
// plane y = 0 facing south (-y), standing on it from x = -5 to 5.
scene::Scene mirror_on_ground(materials::MaterialId mirror_material) {
  scene::Surface ground =
      surface("ground", {{-20, -30, 0}, {20, -30, 0}, {20, 10, 0}, {-20, 10, 0}});
  ground.material = materials::MaterialCatalog::builtin().default_ground();
  scene::Surface mirror = surface("mirror", {{-5, 0, 0}, {5, 0, 0}, {5, 0, 10}, {-5, 0, 10}});
  mirror.material = mirror_material;
  return testing::scene_of({ground, mirror}, 1.0);
}

// rho_s per element, from the elements' materials.
std::vector<double> specular_reflectances(const mesh::ElementTable& elements) {
  std::vector<double> rho_s;
  for (const mesh::Element& element : elements.elements) {
    const materials::MaterialProperties& p = materials::material_properties(element.material);
    rho_s.push_back(p.albedo * (1.0 - p.diffuse_fraction));
  }
  return rho_s;
}

Vec3 sun_from_south(double elevation_deg) {
  const double e = elevation_deg * std::numbers::pi / 180.0;
  return {0.0, -std::cos(e), std::sin(e)};
}

TEST(SpecularSun, AMirrorShowsTheGroundASecondSunOverItsImageStrip) {
  const auto reflector = materials::MaterialCatalog::builtin().find("ideal_reflector");
  ASSERT_TRUE(reflector.has_value());
  const auto p = testing::prepare(mirror_on_ground(*reflector));
  constexpr int kGrid = 8;  // 8 x 8 points per 1 m mirror patch
  const SamplePoints samples = make_sample_points(*p.mesh, p.elements, kGrid, 11);
  const std::vector<double> rho_s = specular_reflectances(p.elements);
  const SpecularSunReflection mirror(samples, p.elements, rho_s);
  ASSERT_FALSE(mirror.empty());

  const Vec3 sun = sun_from_south(kElevation_deg);
  std::vector<double> per_dni(p.elements.elements.size(), 0.0);
  const std::uint64_t rays = mirror.trace(*p.tracer, sun, per_dni);
  // 100 mirror patches x 64 points: a shadow ray and a mirror ray each (nothing shades it).
  EXPECT_EQ(rays, 2u * 6400u);

  // The mirror ray from height z lands at y = -z / tan(e): the strip y in [-11.92, 0], x in
  // [-5, 5]. Patches wholly inside it get rho_s sin(e); patches wholly outside get nothing.
  // Inside, a 1 m ground patch gathers the mirror rays of the jittered strata whose images
  // it covers: each stratum images to (1/8) m x (1/(8 tan e)) m and is wholly in or out of
  // the patch except along its border, so the hit count varies only by the strata its
  // border cuts, at most 2 (8 + 1) + 2 (8 tan e + 1) of them, each a Bernoulli variable
  // (variance <= 1/4), around the expected 64 tan e hits. Patches are held to 4 of those
  // standard deviations; their mean to 3 % (the strip's ~80 patches shrink it ~9 times).
  const double tan_e = std::tan(kElevation_deg * std::numbers::pi / 180.0);
  const double expected_hits = kGrid * kGrid * tan_e;
  const double border_strata = 2.0 * (kGrid + 1) + 2.0 * (kGrid * tan_e + 1);
  const double hit_sd = std::sqrt(border_strata / 4.0);
  const double patch_tolerance = 4.0 * hit_sd / expected_hits;  // ~0.22
  const double strip_end_y = -10.0 / tan_e;
  const double expected = std::sin(kElevation_deg * std::numbers::pi / 180.0);
  double inside_sum = 0.0;
  int inside = 0;
  double sent_on = 0.0;
  for (const mesh::Element& element : p.elements.elements) {
    const mesh::Patch& patch = p.mesh->patches[element.patch_id];
    if (patch.normal.z < 0.5) continue;  // the mirror itself
    const Vec3 c = patch.centroid_m;
    sent_on += per_dni[element.id] * element.area_m2;
    const bool wholly_inside = c.x > -4.5 && c.x < 4.5 && c.y > strip_end_y + 0.5 && c.y < -0.5;
    const bool wholly_outside = c.x < -5.5 || c.x > 5.5 || c.y < strip_end_y - 0.5 || c.y > 0.5;
    if (wholly_inside) {
      inside_sum += per_dni[element.id];
      ++inside;
      EXPECT_NEAR(per_dni[element.id], expected, patch_tolerance * expected)
          << "patch at " << c.x << ", " << c.y;
    }
    if (wholly_outside) {
      EXPECT_EQ(per_dni[element.id], 0.0) << "patch at " << c.x << ", " << c.y;
    }
  }
  ASSERT_GT(inside, 60);
  EXPECT_NEAR(inside_sum / inside, expected, 0.03 * expected);
  // Conservation: all of the mirror's reflected beam, rho_s cos(theta) A, lands on the ground.
  const double cos_incidence = std::cos(kElevation_deg * std::numbers::pi / 180.0);
  EXPECT_NEAR(sent_on, 1.0 * cos_incidence * 100.0, 1e-9 * 100.0);
}

TEST(SpecularSun, DiffuseSurfacesSendNothingOn) {
  const auto p =
      testing::prepare(mirror_on_ground(materials::MaterialCatalog::builtin().default_wall()));
  const SamplePoints samples = make_sample_points(*p.mesh, p.elements, 4, 11);
  const std::vector<double> rho_s = specular_reflectances(p.elements);
  const SpecularSunReflection mirror(samples, p.elements, rho_s);
  EXPECT_TRUE(mirror.empty());
  std::vector<double> per_dni(p.elements.elements.size(), 1.0);
  EXPECT_EQ(mirror.trace(*p.tracer, sun_from_south(kElevation_deg), per_dni), 0u);
  for (const double value : per_dni) EXPECT_EQ(value, 0.0);
}

TEST(SpecularSun, AMirrorFacingAwayFromTheSunSendsNothing) {
  const auto reflector = materials::MaterialCatalog::builtin().find("ideal_reflector");
  ASSERT_TRUE(reflector.has_value());
  const auto p = testing::prepare(mirror_on_ground(*reflector));
  const SamplePoints samples = make_sample_points(*p.mesh, p.elements, 4, 11);
  const SpecularSunReflection mirror(samples, p.elements, specular_reflectances(p.elements));
  std::vector<double> per_dni(p.elements.elements.size(), 1.0);
  const Vec3 sun_from_north{0.0, std::cos(0.7), std::sin(0.7)};
  EXPECT_EQ(mirror.trace(*p.tracer, sun_from_north, per_dni), 0u);
  for (const double value : per_dni) EXPECT_EQ(value, 0.0);
}

}  // namespace
}  // namespace urbanray::viewfactor
