// Rays per second through the urbanray RayTracer interface (the default backend): the
// numbers to hold against raw_embree_bench.cpp, which traces the same rays on the same mesh.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "bench_cities.h"
#include "bench_registry.h"

namespace urbanray::bench {

void BM_Interface_WallRays_Occluded(benchmark::State& state) {
  const auto building_count = static_cast<std::size_t>(state.range(0));
  const std::vector<rt::Ray>& rays = bench_city(building_count).wall_rays;
  const rt::RayTracer& tracer = bench_tracer(building_count);
  std::vector<std::uint8_t> occluded(rays.size());
  for (auto _ : state) {
    tracer.occluded(rays, occluded, rt::Coherence::incoherent);
    benchmark::DoNotOptimize(occluded.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays.size()));
}

void BM_Interface_WallRays_ClosestHit(benchmark::State& state) {
  const auto building_count = static_cast<std::size_t>(state.range(0));
  const std::vector<rt::Ray>& rays = bench_city(building_count).wall_rays;
  const rt::RayTracer& tracer = bench_tracer(building_count);
  std::vector<rt::Hit> hits(rays.size());
  for (auto _ : state) {
    tracer.intersect(rays, hits, rt::Coherence::incoherent);
    benchmark::DoNotOptimize(hits.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays.size()));
}

void BM_Interface_CameraRays_ClosestHit(benchmark::State& state) {
  const auto building_count = static_cast<std::size_t>(state.range(0));
  const std::vector<rt::Ray>& rays = bench_city(building_count).camera_rays;
  const rt::RayTracer& tracer = bench_tracer(building_count);
  std::vector<rt::Hit> hits(rays.size());
  for (auto _ : state) {
    tracer.intersect(rays, hits, rt::Coherence::coherent);
    benchmark::DoNotOptimize(hits.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays.size()));
}

}  // namespace urbanray::bench
