// Registers the rt benchmarks city by city and workload by workload, each interface
// benchmark followed by its raw Embree ceiling, then runs Google Benchmark's usual main.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "bench_registry.h"
#include "rt/ray_tracer_factory.h"
#include "viewfactor_bench.h"

namespace {

using urbanray::bench::BM_Interface_CameraRays_ClosestHit;
using urbanray::bench::BM_Interface_WallRays_ClosestHit;
using urbanray::bench::BM_Interface_WallRays_Occluded;

// With --benchmark_repetitions: the least time, the one least disturbed by other load on a
// shared machine (compare the least of each pair).
double least(const std::vector<double>& values) {
  return *std::min_element(values.begin(), values.end());
}

void add(const char* name, void (*function)(benchmark::State&), long building_count) {
  // Multithreaded inside each call: wall-clock time is the measure.
  benchmark::RegisterBenchmark(name, function)
      ->Arg(building_count)
      ->UseRealTime()
      ->ComputeStatistics("min", least)
      ->Unit(benchmark::kMillisecond);
}

using urbanray::bench::ViewFactorSampling;

void add_view_factors(const char* name, void (*function)(benchmark::State&),
                      const ViewFactorSampling& c) {
  benchmark::RegisterBenchmark(name, function)
      ->Args({c.building_count, c.sample_grid_n, c.rays_per_point})
      ->ArgNames({"buildings", "grid", "rays"})
      ->UseRealTime()
      ->ComputeStatistics("min", least)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  if (urbanray::rt::default_backend() == "brute_force") {
    // O(rays x primitives): 10^11 triangle tests per batch of the smallest city.
    std::fprintf(stderr, "only the brute-force backend was built: nothing worth timing\n");
    return 0;
  }
  // URBANRAY_BENCH_THREADS=n caps TBB (and so both the interface and raw Embree) at n
  // threads; with n = 1 the CPU column is the whole cost of a batch, robust to other load.
  std::unique_ptr<tbb::global_control> thread_limit;
  if (const char* threads = std::getenv("URBANRAY_BENCH_THREADS")) {
    thread_limit = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism,
        static_cast<std::size_t>(std::max(1L, std::strtol(threads, nullptr, 10))));
  }
  for (const long building_count : {4L, 1000L, 10000L}) {
    add("Interface_WallRays_Occluded", BM_Interface_WallRays_Occluded, building_count);
#ifdef URBANRAY_BENCH_RAW_EMBREE
    add("RawEmbree_WallRays_Occluded", urbanray::bench::BM_RawEmbree_WallRays_Occluded,
        building_count);
#endif
    add("Interface_WallRays_ClosestHit", BM_Interface_WallRays_ClosestHit, building_count);
#ifdef URBANRAY_BENCH_RAW_EMBREE
    add("RawEmbree_WallRays_ClosestHit", urbanray::bench::BM_RawEmbree_WallRays_ClosestHit,
        building_count);
#endif
    add("Interface_CameraRays_ClosestHit", BM_Interface_CameraRays_ClosestHit, building_count);
#ifdef URBANRAY_BENCH_RAW_EMBREE
    add("RawEmbree_CameraRays_ClosestHit", urbanray::bench::BM_RawEmbree_CameraRays_ClosestHit,
        building_count);
#endif
  }
  // View-factor sampling against raw Embree on the same rays: a run's default sampling
  // (4 x 4 points of 64 rays per patch, ~40M rays on the 4-box city; the goal's numbers), and
  // 1 point of 16 rays, where the per-element work weighs 64 times more per ray (the
  // 1,000-box city's default sampling would take ~630M rays an iteration: left out).
  for (const ViewFactorSampling& c : {ViewFactorSampling{4, 4, 64}, ViewFactorSampling{4, 1, 16},
                                      ViewFactorSampling{1000, 1, 16}}) {
    add_view_factors("ViewFactors_Sampling", urbanray::bench::BM_ViewFactors_Sampling, c);
#ifdef URBANRAY_BENCH_RAW_EMBREE
    add_view_factors("RawEmbree_ViewFactorRays_ClosestHit",
                     urbanray::bench::BM_RawEmbree_ViewFactorRays_ClosestHit, c);
#endif
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
