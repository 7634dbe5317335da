#include "energy/surface_energy_balance.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "energy/convection.h"

namespace urbanray::energy {
namespace {

using namespace urbanray::materials;  // constructions

// Independent root of eps sigma T^4 + h (T - T_air) - K - eps L = 0 by bisection on
// [100 K, 500 K] (the left side is strictly increasing in T).
double bisect_insulated_K(const SurfaceForcing& f) {
  auto g = [&](double t) {
    return f.emissivity * kStefanBoltzmann_W_m2_K4 * std::pow(t, 4) +
           f.convection_coefficient_W_m2K * (t - f.air_temperature_K) - f.absorbed_shortwave_W_m2 -
           f.emissivity * f.incoming_longwave_W_m2;
  };
  double lo = 100.0, hi = 500.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(SurfaceEnergyBalance, InsulatedNightSurfaceMatchesBisection) {
  // No sun, no conduction: eps sigma T^4 + h (T - T_air) = eps L_in. A clear night sky
  // (L = 280 W/m2) cools the surface below the air.
  for (double wind_m_s : {0.0, 1.0, 5.0}) {
    SurfaceForcing f;
    f.incoming_longwave_W_m2 = 280.0;
    f.emissivity = 0.93;
    f.air_temperature_K = 285.0;
    f.convection_coefficient_W_m2K = exterior_convection_W_m2K(wind_m_s);
    const SurfaceBalance b = solve_insulated_surface_balance(f, 350.0);
    EXPECT_NEAR(b.surface_temperature_K, bisect_insulated_K(f), 1e-6) << wind_m_s;
    EXPECT_LT(b.surface_temperature_K, f.air_temperature_K);
    EXPECT_LT(std::abs(b.residual_W_m2), 1e-3);
    EXPECT_EQ(b.conduction_W_m2, 0.0);
  }
}

TEST(SurfaceEnergyBalance, ConvergesAndTheFluxesAddUpOverTwoDays) {
  // Asphalt ground under a daily cycle of sun, sky longwave and air temperature.
  ConductionSolver solver(asphalt_ground(), 288.0, InnerBoundary::deep_soil(286.0));
  const double dt_s = 600.0;
  double peak_K = 0.0;
  for (int n = 0; n < 2 * 144; ++n) {
    const double hour = std::fmod(n * dt_s / 3600.0, 24.0);
    const double sun = std::max(0.0, std::sin(std::numbers::pi * (hour - 6.0) / 12.0));
    SurfaceForcing f;
    f.absorbed_shortwave_W_m2 = 0.9 * 800.0 * sun;  // asphalt albedo ~0.1
    f.incoming_longwave_W_m2 = 320.0;
    f.emissivity = 0.95;
    f.air_temperature_K = 290.0 + 6.0 * std::sin(2.0 * std::numbers::pi * (hour - 9.0) / 24.0);
    f.convection_coefficient_W_m2K = exterior_convection_W_m2K(2.0);
    const SurfaceBalance b = solve_surface_energy_balance(f, solver, dt_s);
    ASSERT_LT(std::abs(b.residual_W_m2), 1e-3) << n;
    EXPECT_LE(b.iterations, 10) << n;
    // Net radiation = sensible + conduction + residual (by definition, checked against the
    // independently evaluated parts), and conduction = storage + inner flux (the solid's
    // own budget, to round-off).
    const double t4 = std::pow(b.surface_temperature_K, 4);
    EXPECT_NEAR(b.net_radiation_W_m2,
                f.absorbed_shortwave_W_m2 +
                    f.emissivity * (f.incoming_longwave_W_m2 - kStefanBoltzmann_W_m2_K4 * t4),
                1e-9);
    EXPECT_NEAR(b.sensible_heat_W_m2,
                f.convection_coefficient_W_m2K * (b.surface_temperature_K - f.air_temperature_K),
                1e-9);
    EXPECT_NEAR(b.net_radiation_W_m2 - b.sensible_heat_W_m2 - b.conduction_W_m2, b.residual_W_m2,
                1e-9);
    EXPECT_NEAR(b.conduction_W_m2, b.storage_W_m2 + b.inner_flux_W_m2,
                1e-9 * (std::abs(b.conduction_W_m2) + std::abs(b.inner_flux_W_m2)) + 1e-12);
    EXPECT_DOUBLE_EQ(solver.surface_temperature_K(), b.surface_temperature_K);
    peak_K = std::max(peak_K, b.surface_temperature_K);
  }
  // A sunlit asphalt surface runs well above the air in the afternoon.
  EXPECT_GT(peak_K, 300.0);
  EXPECT_LT(peak_K, 340.0);
}

TEST(SurfaceEnergyBalance, IteratingTheLinearisedStepGivesTheSameAnswer) {
  // The brief's formulation: repeat step_linearised with eps sigma T^4 linearised about the
  // iterate, on copies of the solver, until the surface temperature settles.
  SurfaceForcing f;
  f.absorbed_shortwave_W_m2 = 500.0;
  f.incoming_longwave_W_m2 = 330.0;
  f.emissivity = 0.9;
  f.air_temperature_K = 295.0;
  f.convection_coefficient_W_m2K = 12.0;
  const ConductionSolver start(concrete_roof(), 292.0, InnerBoundary::indoor_air(294.0));
  ConductionSolver direct = start;
  const SurfaceBalance b = solve_surface_energy_balance(f, direct, 900.0);
  double t_K = start.surface_temperature_K();
  for (int k = 0; k < 30; ++k) {
    const double es = f.emissivity * kStefanBoltzmann_W_m2_K4;
    const double a = f.absorbed_shortwave_W_m2 + f.emissivity * f.incoming_longwave_W_m2 +
                     3.0 * es * std::pow(t_K, 4) +
                     f.convection_coefficient_W_m2K * f.air_temperature_K;
    const double bb = 4.0 * es * std::pow(t_K, 3) + f.convection_coefficient_W_m2K;
    ConductionSolver trial = start;
    trial.step_linearised(900.0, a, bb);
    t_K = trial.surface_temperature_K();
  }
  EXPECT_NEAR(t_K, b.surface_temperature_K, 1e-8);
}

}  // namespace
}  // namespace urbanray::energy
