// The rt benchmarks, registered by bench_main.cpp in pairs (interface, then raw Embree on the
// same city and rays) so that each pair runs back to back under the same machine load.
#pragma once

#include <benchmark/benchmark.h>

namespace urbanray::bench {

// state.range(0): the number of boxes of the city (bench_cities.h).
void BM_Interface_WallRays_Occluded(benchmark::State& state);
void BM_Interface_WallRays_ClosestHit(benchmark::State& state);
void BM_Interface_CameraRays_ClosestHit(benchmark::State& state);
// The whole view-factor model (viewfactor_bench.cpp), rays per second.
void BM_ViewFactors_Sampling(benchmark::State& state);
#ifdef URBANRAY_BENCH_RAW_EMBREE
void BM_RawEmbree_WallRays_Occluded(benchmark::State& state);
void BM_RawEmbree_WallRays_ClosestHit(benchmark::State& state);
void BM_RawEmbree_CameraRays_ClosestHit(benchmark::State& state);
// Raw Embree on exactly the rays the view-factor model traced.
void BM_RawEmbree_ViewFactorRays_ClosestHit(benchmark::State& state);
#endif

}  // namespace urbanray::bench
