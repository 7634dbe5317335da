// Shortwave, longwave and sensors over open, level ground under a known sky, where the
// answers are closed-form: a ground element sees the whole sky (sky view factor exactly 1)
// and receives DNI cos(zenith) + DHI; a sensor's upward plane receives the same, its downward
// plane the ground's reflection albedo * GHI (the ground beyond the domain is the same open
// field), and its vertical planes half sky and half ground.
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/physical_constants.h"
#include "materials/material_catalog.h"
#include "materials/material_properties.h"
#include "radiation/element_surfaces.h"
#include "radiation/longwave_model.h"
#include "radiation/sensor_model.h"
#include "radiation/shortwave_model.h"
#include "simulation/simulation.h"
#include "viewfactor/view_factor_model.h"
#include "viewfactor/view_factor_scenes.h"

namespace urbanray::radiation {
namespace {

constexpr double kZenith_deg = 40.0, kDni_W_m2 = 700.0, kDhi_W_m2 = 120.0;
constexpr double kSkyLongwave_W_m2 = 330.0, kSurface_K = 300.0;

scene::Scene open_ground() {
  scene::Scene scene = viewfactor::testing::scene_of({}, 4.0);
  scene::Ground ground;
  ground.material = *materials::MaterialCatalog::builtin().find("asphalt");
  ground.x0_m = -20.0;
  ground.y0_m = -20.0;
  ground.x1_m = 20.0;
  ground.y1_m = 20.0;
  scene.ground = ground;
  return scene;
}

sky::ForcingStep noon_step() {
  sky::ForcingStep step;
  step.sun_zenith_deg = kZenith_deg;
  step.sun_azimuth_deg = 180.0;  // due south
  step.dni_W_m2 = kDni_W_m2;
  step.dhi_W_m2 = kDhi_W_m2;
  step.ghi_W_m2 = kDni_W_m2 * std::cos(kZenith_deg * std::numbers::pi / 180.0) + kDhi_W_m2;
  step.air_temperature_C = kSurface_K - 273.15;  // the field beyond is at the surfaces' T
  step.sky_longwave_W_m2 = kSkyLongwave_W_m2;
  step.wind_speed_m_s = 2.0;
  step.time = {2003, 7, 31, 12, 0, 0.0, 1.0};
  return step;
}

struct OpenGroundRun {
  viewfactor::testing::Prepared prepared;
  ElementSurfaces surfaces;
  std::unique_ptr<simulation::Simulation> sim;
  viewfactor::ViewFactorModel* vf = nullptr;
  ShortwaveModel* shortwave = nullptr;
  LongwaveModel* longwave = nullptr;
  SensorModel* sensors = nullptr;
};

std::unique_ptr<OpenGroundRun> run_open_ground(DiffuseSky sky_model) {
  auto run = std::make_unique<OpenGroundRun>();
  run->prepared = viewfactor::testing::prepare(open_ground());
  const auto& elements = run->prepared.elements;
  run->surfaces = element_surfaces(*run->prepared.mesh, elements);
  run->sim = std::make_unique<simulation::Simulation>(
      *run->prepared.mesh, elements.elements.size(), *run->prepared.tracer,
      std::vector<sky::ForcingStep>{noon_step()}, 1800.0);
  const auto temperature = run->sim->state().add<double>("surface_temperature", "K", kSurface_K);
  viewfactor::ViewFactorSettings vf_settings;
  vf_settings.sample_grid_n = 2;
  vf_settings.rays_per_point = 64;
  run->vf = &run->sim->add(std::make_unique<viewfactor::ViewFactorModel>(elements, vf_settings, 5));
  const materials::MaterialId asphalt = *materials::MaterialCatalog::builtin().find("asphalt");
  ShortwaveSettings sw;
  sw.sky = sky_model;
  sw.beyond_domain_ground = asphalt;
  sw.exchange.tolerance_W_m2 = 1e-9;
  run->shortwave = &run->sim->add(std::make_unique<ShortwaveModel>(*run->vf, run->surfaces, sw));
  LongwaveSettings lw;
  lw.beyond_domain_ground = asphalt;
  lw.exchange.tolerance_W_m2 = 1e-9;
  run->longwave =
      &run->sim->add(std::make_unique<LongwaveModel>(*run->vf, run->surfaces, temperature, lw));
  std::vector<SensorPoint> points{{"station", {0.0, 0.0, 1.5}, true, {0, 0, 1}},
                                  {"up", {3.0, 1.0, 1.0}, false, {0, 0, 1}}};
  SensorSettings sensor_settings;
  sensor_settings.rays = 4096;
  run->sensors = &run->sim->add(std::make_unique<SensorModel>(
      std::move(points), *run->vf, *run->shortwave, *run->longwave, sensor_settings));
  run->sim->run();
  return run;
}

double cos_zenith() { return std::cos(kZenith_deg * std::numbers::pi / 180.0); }
double ghi() { return kDni_W_m2 * cos_zenith() + kDhi_W_m2; }
double asphalt_albedo() {
  return materials::material_properties(*materials::MaterialCatalog::builtin().find("asphalt"))
      .albedo;
}

TEST(OpenGround, ElementsReceiveTheGlobalIrradiance) {
  const auto run = run_open_ground(DiffuseSky::isotropic);
  const auto& state = run->sim->state();
  const auto direct = state.values(run->shortwave->direct);
  const auto diffuse = state.values(run->shortwave->diffuse);
  const auto reflected = state.values(run->shortwave->reflected);
  const auto absorbed = state.values(run->shortwave->absorbed);
  const auto sunlit = state.values(run->vf->sunlit_fraction);
  const auto& svf = run->vf->view_factors().sky.sky_view_factor;
  for (std::size_t e = 0; e < direct.size(); ++e) {
    ASSERT_EQ(svf[e], 1.0) << e;
    ASSERT_EQ(sunlit[e], 1.0) << e;
    ASSERT_NEAR(direct[e], kDni_W_m2 * cos_zenith(), 1e-9) << e;
    // The 145 float bin weights sum to 1 to float precision.
    ASSERT_NEAR(diffuse[e], kDhi_W_m2, 1e-4) << e;
    ASSERT_NEAR(reflected[e], 0.0, 1e-9) << e;
    ASSERT_NEAR(absorbed[e], (1.0 - asphalt_albedo()) * ghi(), 1e-4) << e;
  }
}

TEST(OpenGround, PerezSkyGivesTheDiffuseHorizontalIrradianceOnAverage) {
  const auto run = run_open_ground(DiffuseSky::perez);
  const auto diffuse = run->sim->state().values(run->shortwave->diffuse);
  // Each element's diffuse is an independent Monte Carlo estimate of DHI (its rays bin the
  // Perez radiance by Tregenza patch); their mean lies within 3 standard errors of DHI, plus
  // the 0.5 % quadrature error of the patch shares.
  double sum = 0.0, sum_sq = 0.0;
  for (const double value : diffuse) {
    sum += value;
    sum_sq += value * value;
  }
  const double n = static_cast<double>(diffuse.size());
  const double mean = sum / n;
  const double stderr_W_m2 = std::sqrt((sum_sq / n - mean * mean) / (n - 1.0));
  EXPECT_GT(stderr_W_m2, 0.0);
  EXPECT_NEAR(mean, kDhi_W_m2, 3.0 * stderr_W_m2 + 0.005 * kDhi_W_m2);
}

TEST(OpenGround, SixDirectionalSensorSeesSkySunAndGround) {
  const auto run = run_open_ground(DiffuseSky::isotropic);
  ASSERT_EQ(run->sensors->readings().size(), 2u);
  const SensorReading& station = run->sensors->readings()[0];
  const double reflected_W_m2 = asphalt_albedo() * ghi();
  const double tolerance_W_m2 = 1e-3;                   // float bin weights of the ground elements
  EXPECT_NEAR(station.shortwave_W_m2[0], ghi(), 1e-9);  // down: from above
  EXPECT_NEAR(station.shortwave_W_m2[1], reflected_W_m2, tolerance_W_m2);  // up: from below
  EXPECT_NEAR(station.longwave_W_m2[0], kSkyLongwave_W_m2, 1e-9);
  const double eps =
      materials::material_properties(*materials::MaterialCatalog::builtin().find("asphalt"))
          .emissivity;
  const double ground_exitance_W_m2 =
      eps * black_body_exitance_W_m2(kSurface_K) + (1.0 - eps) * kSkyLongwave_W_m2;
  EXPECT_NEAR(station.longwave_W_m2[1], ground_exitance_W_m2, tolerance_W_m2);

  // Vertical planes: sky view 1/2 within its standard error; the sun (due south, 50 degrees
  // up) lights only the plane facing south.
  const auto& views = run->sensors->views();
  const double sin_zenith = std::sin(kZenith_deg * std::numbers::pi / 180.0);
  for (std::size_t d = 2; d < 6; ++d) {
    const auto& view = views[d];
    EXPECT_NEAR(view.sky_view_factor, 0.5, 4.0 * view.sky_view_stderr) << d;
    const double facing_sun = d == 4 ? kDni_W_m2 * sin_zenith : 0.0;
    const double expected_W_m2 = facing_sun + kDhi_W_m2 * view.sky_view_factor +
                                 reflected_W_m2 * (1.0 - view.sky_view_factor);
    EXPECT_NEAR(station.shortwave_W_m2[d], expected_W_m2, tolerance_W_m2) << d;
  }
  // The plane sensor facing up agrees with the station's upward plane.
  EXPECT_NEAR(run->sensors->readings()[1].plane_shortwave_W_m2, ghi(), 1e-9);
}

}  // namespace
}  // namespace urbanray::radiation
