// Rays per second of the whole view-factor model (sample points, ray generation, tracing
// through the interface, accumulation of sky, sky bins and sparse factors); its raw Embree
// counterpart, BM_RawEmbree_ViewFactorRays_ClosestHit, traces the same rays (recorded here).
#include "viewfactor_bench.h"

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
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

ViewFactorSampling view_factor_sampling_of(const benchmark::State& state) {
  return {static_cast<long>(state.range(0)), static_cast<int>(state.range(1)),
          static_cast<int>(state.range(2))};
}

viewfactor::ViewFactorSettings settings_of(const ViewFactorSampling& sampling) {
  viewfactor::ViewFactorSettings settings;
  settings.sample_grid_n = sampling.sample_grid_n;
  settings.rays_per_point = sampling.rays_per_point;
  return settings;
}

const std::vector<rt::Ray>& view_factor_rays(const ViewFactorSampling& sampling) {
  static std::map<ViewFactorSampling, std::unique_ptr<std::vector<rt::Ray>>> recorded;
  auto& rays = recorded[sampling];
  if (!rays) {
    rays = std::make_unique<std::vector<rt::Ray>>();
    const auto building_count = static_cast<std::size_t>(sampling.building_count);
    const BenchCity& city = bench_city(building_count);
    const RecordingTracer recorder(bench_tracer(building_count), *rays);
    // compute_view_factors calls the tracer from several threads at once; on one thread its
    // calls come one after another.
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    viewfactor::compute_view_factors(city.mesh, mesh::one_element_per_patch(city.mesh), recorder,
                                     settings_of(sampling), kSeed);
  }
  return *rays;
}

void BM_ViewFactors_Sampling(benchmark::State& state) {
  const ViewFactorSampling sampling = view_factor_sampling_of(state);
  const auto building_count = static_cast<std::size_t>(sampling.building_count);
  const BenchCity& city = bench_city(building_count);
  const rt::RayTracer& tracer = bench_tracer(building_count);
  const mesh::ElementTable elements = mesh::one_element_per_patch(city.mesh);
  const viewfactor::ViewFactorSettings settings = settings_of(sampling);
  std::uint64_t rays = 0;
  for (auto _ : state) {
    const auto result =
        viewfactor::compute_view_factors(city.mesh, elements, tracer, settings, kSeed);
    rays += result.rays_traced;
    benchmark::DoNotOptimize(result.sky.sky_view_factor.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(rays));
  state.counters["elements"] = static_cast<double>(elements.elements.size());
  // Which vector kernel drew the directions (the rates depend on it).
  const viewfactor::HemisphereBatch directions(settings.rays_per_point);
  state.SetLabel("directions: " + std::string(directions.kernel_name()));
}

}  // namespace urbanray::bench
