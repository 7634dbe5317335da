// Rays per second of the whole view-factor model (sample points, ray generation, tracing
// through the interface, accumulation of sky, sky bins and sparse factors); its raw Embree
// counterpart, BM_RawEmbree_ViewFactorRays_ClosestHit, traces the same rays (recorded here).
#include "viewfactor_bench.h"

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include "bench_cities.h"
#include "bench_registry.h"
#include "mesh/element.h"
#include "viewfactor/hemisphere_batch.h"

namespace urbanray::bench {
namespace {

constexpr std::uint64_t kSeed = 1;

// Forwards to the benchmark's tracer, keeping a copy of every ray (not thread-safe: record
// on one thread).
class RecordingTracer final : public rt::RayTracer {
 public:
  RecordingTracer(const rt::RayTracer& inner, std::vector<rt::Ray>& sink)
      : inner_(inner), sink_(sink) {}
  std::string_view backend_name() const override { return inner_.backend_name(); }
  void intersect(std::span<const rt::Ray> rays, std::span<rt::Hit> hits,
                 rt::Coherence coherence) const override {
    sink_.insert(sink_.end(), rays.begin(), rays.end());
    inner_.intersect(rays, hits, coherence);
  }
  void occluded(std::span<const rt::Ray> rays, std::span<std::uint8_t> occluded,
                rt::Coherence coherence) const override {
    sink_.insert(sink_.end(), rays.begin(), rays.end());
    inner_.occluded(rays, occluded, coherence);
  }

 private:
  const rt::RayTracer& inner_;
  std::vector<rt::Ray>& sink_;
};

}  // namespace

// 1 x 1 points and 16 rays per patch unless URBANRAY_BENCH_VF_SAMPLE_GRID_N and
// URBANRAY_BENCH_VF_RAYS_PER_POINT say otherwise (4 and 64 are a run's defaults).
viewfactor::ViewFactorSettings bench_view_factor_settings() {
  const auto from_environment = [](const char* name, int fallback) {
    const char* text = std::getenv(name);
    return text != nullptr ? std::max(1, std::atoi(text)) : fallback;
  };
  viewfactor::ViewFactorSettings settings;
  settings.sample_grid_n = from_environment("URBANRAY_BENCH_VF_SAMPLE_GRID_N", 1);
  settings.rays_per_point = from_environment("URBANRAY_BENCH_VF_RAYS_PER_POINT", 16);
  return settings;
}

const std::vector<rt::Ray>& view_factor_rays(std::size_t building_count) {
  static std::map<std::size_t, std::unique_ptr<std::vector<rt::Ray>>> recorded;
  auto& rays = recorded[building_count];
  if (!rays) {
    rays = std::make_unique<std::vector<rt::Ray>>();
    const BenchCity& city = bench_city(building_count);
    const RecordingTracer recorder(bench_tracer(building_count), *rays);
    // compute_view_factors calls the tracer from several threads at once; on one thread its
    // calls come one after another.
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    viewfactor::compute_view_factors(city.mesh, mesh::one_element_per_patch(city.mesh), recorder,
                                     bench_view_factor_settings(), kSeed);
  }
  return *rays;
}

void BM_ViewFactors_Sampling(benchmark::State& state) {
  const auto building_count = static_cast<std::size_t>(state.range(0));
  const BenchCity& city = bench_city(building_count);
  const rt::RayTracer& tracer = bench_tracer(building_count);
  const mesh::ElementTable elements = mesh::one_element_per_patch(city.mesh);
  std::uint64_t rays = 0;
  for (auto _ : state) {
    const auto result = viewfactor::compute_view_factors(city.mesh, elements, tracer,
                                                         bench_view_factor_settings(), kSeed);
    rays += result.rays_traced;
    benchmark::DoNotOptimize(result.sky.sky_view_factor.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(rays));
  state.counters["elements"] = static_cast<double>(elements.elements.size());
  // Which vector kernel drew the directions (the rates depend on it).
  const viewfactor::HemisphereBatch directions(bench_view_factor_settings().rays_per_point);
  state.SetLabel("directions: " + std::string(directions.kernel_name()));
}

}  // namespace urbanray::bench
