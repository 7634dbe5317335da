// A run through the library call `urbanray run` makes (pipeline/run.h), in process:
//   BM_Run_Canyon          the bundled Gothenburg canyon, whole: one spin-up day and three days
//                          of 30-minute steps, default sampling (4 x 4 points, 64 rays), as
//                          `urbanray run examples/gothenburg-canyon/scene.xml` does, without
//                          writing the files
//   BM_Run_Step/boxes      one step of every model of a random box city's run (shadow rays,
//                          shortwave, longwave, energy balance; a spin-up step, so nothing is
//                          recorded), after the view factors were sampled once (1 x 1 point,
//                          32 rays, 10 m patches) outside the timing
// items_per_second counts elements and steps. The CPU column is the whole process's.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "pipeline/run.h"
#include "pipeline/run_options.h"
#include "scene/scene_loader.h"
#include "sky/local_time.h"
#include "support/random_city.h"

namespace urbanray::bench {
namespace {

constexpr std::uint64_t kSeed = 1;

void BM_Run_Canyon(benchmark::State& state) {
  const scene::Scene scene =
      scene::load_scene(URBANRAY_EXAMPLES_DIR "/gothenburg-canyon/scene.xml");
  const pipeline::RunOptions options = pipeline::run_options_for(scene);
  std::size_t elements = 0, steps = 0;
  for (auto _ : state) {
    const std::unique_ptr<pipeline::Run> run = pipeline::run_scene(scene, options);
    elements = run->elements().elements.size();
    steps = run->step_count();
    benchmark::DoNotOptimize(run->energy_model().max_residual_W_m2());
  }
  state.counters["elements"] = static_cast<double>(elements);
  state.counters["steps"] = static_cast<double>(steps);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(steps));
}

// A random box city under the synthetic clear sky at noon of 30 July, one day long.
scene::Scene timed_city(long boxes) {
  scene::Scene scene = support::make_random_box_city(static_cast<std::size_t>(boxes), kSeed, 10.0);
  scene.location = {57.70, 12.00, 1.0, 10.0};
  sky::SimulationPeriod period;
  period.start = sky::parse_local_date_time("2021-07-30T12:00", 1.0);
  period.end = sky::parse_local_date_time("2021-07-30T13:00", 1.0);
  period.step_min = 60.0;
  scene.period = period;
  sky::WeatherSource weather;
  weather.kind = sky::WeatherSourceKind::clear_sky;
  scene.weather = weather;
  return scene;
}

void BM_Run_Step(benchmark::State& state) {
  scene::Scene scene = timed_city(state.range(0));
  pipeline::RunOptions options = pipeline::run_options_for(scene);
  options.physics.sample_grid_n = 1;
  options.physics.rays_per_point = 32;
  pipeline::Run run(std::move(scene), options);
  run.start();                       // the view factors, sampled once
  for (auto _ : state) run.step(0);  // the spin-up's first step: noon
  const auto elements = static_cast<std::int64_t>(run.elements().elements.size());
  state.counters["elements"] = static_cast<double>(elements);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * elements);
}

BENCHMARK(BM_Run_Canyon)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Run_Step)->Arg(8)->Arg(60)->Arg(600)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace urbanray::bench

BENCHMARK_MAIN();
