// Sun positions per second (NREL SPA, sky/solar_position.h): the cost of the sky's share of a
// simulation step, which needs one position per time step (8,760 for an hourly year) and per
// sun-direction bin. Dominated by the 187 periodic terms and 63 nutation terms of each call.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "sky/local_time.h"
#include "sky/solar_position.h"

namespace urbanray::bench {
namespace {

sky::SolarInput golden_colorado() {
  sky::SolarInput input;  // the SPA paper's site
  input.time = sky::parse_local_date_time("2003-01-01T00:30:00-07:00");
  input.latitude_deg = 39.742476;
  input.longitude_deg = -105.1786;
  input.elevation_m = 1830.14;
  input.pressure_mbar = 820.0;
  input.temperature_C = 11.0;
  input.delta_t_s = 67.0;
  input.slope_deg = 30.0;
  input.azimuth_rotation_deg = -10.0;
  return input;
}

// Every hour of a year, as a weather-driven run asks for them (ΔT given).
void BM_SolarPosition_HourlyYear(benchmark::State& state) {
  sky::SolarInput input = golden_colorado();
  const sky::LocalDateTime start = input.time;
  for (auto _ : state) {
    double sum = 0.0;
    for (int hour = 0; hour < 8760; ++hour) {
      input.time = sky::local_midnight_plus(start, 1800.0 + 3600.0 * hour);
      sum += sky::solar_position(input).apparent_zenith_deg;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 8760);
}

// One position with ΔT from Espenak & Meeus (the command-line default).
void BM_SolarPosition_DefaultDeltaT(benchmark::State& state) {
  sky::SolarInput input = golden_colorado();
  input.delta_t_s.reset();
  for (auto _ : state) {
    benchmark::DoNotOptimize(sky::solar_position(input));
  }
  state.SetItemsProcessed(state.iterations());
}

// Sunrise, transit and sunset: three geocentric positions and the A.2 interpolation.
void BM_SunTimes(benchmark::State& state) {
  const sky::SolarInput input = golden_colorado();
  for (auto _ : state) {
    benchmark::DoNotOptimize(sky::sun_times(input));
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_SolarPosition_HourlyYear)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolarPosition_DefaultDeltaT);
BENCHMARK(BM_SunTimes);

}  // namespace
}  // namespace urbanray::bench

BENCHMARK_MAIN();
