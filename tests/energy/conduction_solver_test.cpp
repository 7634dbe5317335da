#include "energy/conduction_solver.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace urbanray::energy {
namespace {

using namespace urbanray::materials;  // constructions

// A dense concrete-like slab: kappa = 1.4 / (2300 * 900) = 6.76e-7 m2/s, daily damping
// depth d = sqrt(2 kappa / omega) = 0.1364 m; 1.2 m is 8.8 d, so the fixed bottom sees an
// amplitude of exp(-8.8) = 1.5e-4 A: the slab is semi-infinite for the daily wave.
constexpr double kConductivity_W_mK = 1.4;
constexpr double kDensity_kg_m3 = 2300.0;
constexpr double kSpecificHeat_J_kgK = 900.0;
constexpr double kDay_s = 86400.0;

Construction thick_slab() {
  return Construction{{Layer{1.2, kConductivity_W_mK, kDensity_kg_m3, kSpecificHeat_J_kgK}}};
}

TEST(ConductionSolver, MatchesThePeriodicallyForcedSemiInfiniteSolid) {
  // Carslaw & Jaeger (1959), "Conduction of Heat in Solids", 2nd ed., §2.6: with
  // T(0,t) = T_mean + A cos(omega t), T(x,t) = T_mean + A exp(-x/d) cos(omega t - x/d),
  // d = sqrt(2 kappa / omega). Backward Euler with dt = 600 s errs by about
  // omega dt / 4 (x/d) = 0.011 (x/d) in the depth exponent and phase (see the header), well
  // inside 2 % of A and 0.1 rad at d and 2d; 2 mm surface cells growing by 1.1 to 1 cm
  // resolve d with 14 cells.
  const double mean_K = 290.0, amplitude_K = 10.0;
  const double omega = 2.0 * std::numbers::pi / kDay_s;
  const double kappa = kConductivity_W_mK / (kDensity_kg_m3 * kSpecificHeat_J_kgK);
  const double d_m = std::sqrt(2.0 * kappa / omega);
  ConductionSolver solver(thick_slab(), mean_K, InnerBoundary::deep_soil(mean_K),
                          GridOptions{0.002, 1.1, 0.01});
  const double dt_s = 600.0;
  const int steps_per_day = static_cast<int>(kDay_s / dt_s);
  // Spin-up: the slowest transient of a 1.2 m slab pinned at both ends decays with time
  // constant L^2 / (pi^2 kappa) = 2.5 days; 8 days leave exp(-3.2) of a start transient
  // that is itself a small fraction of A at depth.
  const int spin_up_days = 8;
  double t_s = 0.0;
  for (int n = 0; n < spin_up_days * steps_per_day; ++n) {
    t_s += dt_s;
    solver.step_surface_temperature(dt_s, mean_K + amplitude_K * std::cos(omega * t_s));
  }
  // One more day: project the temperature at x = d and 2d on cos and sin (a discrete
  // Fourier coefficient over a whole period, exact for a sampled sinusoid).
  const double depths_m[2] = {d_m, 2.0 * d_m};
  double c[2] = {0.0, 0.0}, s[2] = {0.0, 0.0};
  for (int n = 0; n < steps_per_day; ++n) {
    t_s += dt_s;
    solver.step_surface_temperature(dt_s, mean_K + amplitude_K * std::cos(omega * t_s));
    for (int k = 0; k < 2; ++k) {
      const double deviation_K = solver.temperature_at_depth_K(depths_m[k]) - mean_K;
      c[k] += 2.0 / steps_per_day * deviation_K * std::cos(omega * t_s);
      s[k] += 2.0 / steps_per_day * deviation_K * std::sin(omega * t_s);
    }
  }
  for (int k = 0; k < 2; ++k) {
    const double x_over_d = depths_m[k] / d_m;
    const double amplitude = std::hypot(c[k], s[k]);
    const double phase_lag_rad = std::atan2(s[k], c[k]);
    EXPECT_NEAR(amplitude, amplitude_K * std::exp(-x_over_d), 0.02 * amplitude_K) << x_over_d;
    EXPECT_NEAR(phase_lag_rad, x_over_d, 0.1) << x_over_d;
  }
}

TEST(ConductionSolver, ClosesTheEnergyBudgetEveryStep) {
  // Per step: dt (q_surface - q_inner) = change of stored energy, to round-off, for all
  // three kinds of surface condition, on the layered constructions.
  for (const Construction& construction : {brick_wall(), concrete_roof(), asphalt_ground()}) {
    ConductionSolver solver(construction, 288.0, InnerBoundary::indoor_air(295.0));
    const double dt_s = 900.0;
    for (int n = 0; n < 300; ++n) {
      const double before_J_m2 = solver.stored_energy_J_m2();
      const double phase = 2.0 * std::numbers::pi * n * dt_s / kDay_s;
      switch (n % 3) {
        case 0: solver.step(dt_s, 300.0 * std::sin(phase)); break;
        case 1: solver.step_surface_temperature(dt_s, 290.0 + 15.0 * std::sin(phase)); break;
        default: solver.step_linearised(dt_s, 400.0 + 6000.0, 20.0); break;
      }
      const double change_J_m2 = solver.stored_energy_J_m2() - before_J_m2;
      const double budget_J_m2 = dt_s * (solver.conduction_flux_W_m2() - solver.inner_flux_W_m2());
      const double scale_J_m2 =
          dt_s * (std::abs(solver.conduction_flux_W_m2()) + std::abs(solver.inner_flux_W_m2()));
      EXPECT_NEAR(change_J_m2, budget_J_m2, 1e-9 * scale_J_m2) << n;
    }
  }
}

TEST(ConductionSolver, LinearisedConditionHoldsAtTheSurface) {
  // q_in = a - b T_s must hold with the reported surface temperature and flux.
  ConductionSolver solver(concrete_roof(), 285.0, InnerBoundary::indoor_air(293.0));
  solver.step_linearised(600.0, 6500.0, 21.0);
  EXPECT_NEAR(solver.conduction_flux_W_m2(), 6500.0 - 21.0 * solver.surface_temperature_K(), 1e-9);
}

TEST(ConductionSolver, SteadyStateFluxIsTheSeriesResistanceFlux) {
  // Steady conduction through layers in series: q = (T_s - T_in) / (sum t/k + R_si).
  // The harmonic-mean conductances make the discrete steady profile exact.
  const Construction wall = brick_wall();
  const InnerBoundary inner = InnerBoundary::indoor_air(293.15);
  ConductionSolver solver(wall, 280.0, inner);
  const double surface_K = 273.15;
  for (int n = 0; n < 20; ++n) solver.step_surface_temperature(1e12, surface_K);
  const double expected_W_m2 =
      (surface_K - inner.temperature_K) / (wall.resistance_m2K_W() + inner.resistance_m2K_W);
  EXPECT_NEAR(wall.resistance_m2K_W(), 0.1 / 0.84 * 2 + 0.1 / 0.04, 1e-12);
  EXPECT_NEAR(solver.conduction_flux_W_m2(), expected_W_m2, 1e-9 * std::abs(expected_W_m2));
  EXPECT_NEAR(solver.inner_flux_W_m2(), expected_W_m2, 1e-9 * std::abs(expected_W_m2));
  // A given flux in steady state: T_s = T_in + q R_total.
  ConductionSolver flux_solver(wall, 280.0, inner);
  for (int n = 0; n < 20; ++n) flux_solver.step(1e12, 50.0);
  EXPECT_NEAR(flux_solver.surface_temperature_K(),
              inner.temperature_K + 50.0 * (wall.resistance_m2K_W() + inner.resistance_m2K_W),
              1e-6);
}

TEST(ConductionSolver, SurfaceResponsePredictsTheStep) {
  ConductionSolver solver(asphalt_ground(), 285.0, InnerBoundary::deep_soil(283.0));
  solver.step(900.0, 200.0);
  const SurfaceResponse response = solver.surface_response(900.0);
  ConductionSolver copy = solver;
  copy.step_surface_temperature(900.0, 301.0);
  EXPECT_NEAR(response.flux_W_m2(301.0), copy.conduction_flux_W_m2(), 1e-8);
  EXPECT_GT(response.conductance_W_m2K, 0.0);
}

TEST(ConductionSolver, GridRefinesTowardTheSurface) {
  ConductionSolver solver(asphalt_ground(), 285.0, InnerBoundary::deep_soil(283.0));
  const auto& centres = solver.cell_centres_m();
  ASSERT_GT(centres.size(), 10u);
  EXPECT_NEAR(centres[0], 0.001, 2e-4);  // half of the ~2 mm surface cell
  const double first_m = 2.0 * centres[0];
  const double second_m = 2.0 * (centres[1] - first_m);
  EXPECT_GT(second_m, first_m);
  Construction fixed = thick_slab();
  fixed.layers[0].nodes = 7;
  EXPECT_EQ(ConductionSolver(fixed, 280.0, InnerBoundary::deep_soil(280.0)).cell_count(), 7u);
}

}  // namespace
}  // namespace urbanray::energy
