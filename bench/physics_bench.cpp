// One physics step - shortwave, longwave, energy balance - on synthetic cities of ~10^3 to
// ~10^6 elements (issue 4, "Performance": one step for 100,000 elements in under 1 s on 2
// cores, without the sun's shadow rays; how each part scales; bytes per element).
//
// Each city is a random box city (tests/support/random_city.h) with 10 m patches and one
// element per patch; its view factors are sampled once, outside every timed loop, with cheap
// settings (1 x 1 sample point, 32 rays per patch) so that setup takes seconds, and the sunlit
// fraction of one noon sun is traced once. The timed loops then run exactly what the models'
// step() runs:
//   BM_Shortwave_Step     ShortwaveSolver::solve (direct, Perez diffuse, radiosity)
//   BM_Longwave_Step      LongwaveSolver::solve (sky, emission, exchange), warm-started
//   BM_EnergyBalance_Step EnergyBalanceModel::step (Newton balance + implicit conduction)
//   BM_PhysicsStep        the three in sequence, as a simulation step runs them
// items_per_second counts elements; the CPU column is the whole process's (CPU / wall is the
// parallelism a step got: ~2 on the 2-core machine when nothing else runs). Counters:
// elements, factor_entries, the exchange solves' sweeps per step (sw_sweeps, lw_sweeps), and
// bytes per element of (a) the view factors (B_per_el_vf_held: vector capacities,
// B_per_el_vf_used: sizes; B_per_el_samples: the sample points kept for the shadow rays),
// (b) the radiation solvers with their element surfaces, (c) the conduction solvers, (d) the
// per-element field state of a run.
// Environment: URBANRAY_BENCH_THREADS caps TBB, URBANRAY_BENCH_MAX_ELEMENTS leaves out larger
// cities, URBANRAY_BENCH_SAMPLE_GRID_N / URBANRAY_BENCH_RAYS_PER_POINT set the view-factor
// sampling. docs/performance.md has the numbers and how to reproduce them.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include "core/check.h"
#include "energy/energy_balance_model.h"
#include "materials/material_catalog.h"
#include "materials/material_properties.h"
#include "mesh/element.h"
#include "mesh/mesh.h"
#include "noon_forcing.h"
#include "radiation/element_surfaces.h"
#include "radiation/longwave.h"
#include "radiation/longwave_model.h"
#include "radiation/shortwave.h"
#include "radiation/shortwave_model.h"
#include "radiation/sky_patch_radiance.h"
#include "rt/ray_tracer_factory.h"
#include "simulation/field_state.h"
#include "simulation/simulation.h"
#include "sky/forcing.h"
#include "sky/perez_sky.h"
#include "support/random_city.h"
#include "viewfactor/sunlit_fraction.h"
#include "viewfactor/view_factor_model.h"
#include "viewfactor/view_factors.h"

namespace urbanray::bench {
namespace {

constexpr std::uint64_t kSeed = 1;
constexpr double kPatchSize_m = 10.0;
constexpr double kStep_s = 600.0;

// Boxes per city for each element-count target: a 10 m patch mesh of the random box city has
// ~167 patches per box (1073, 10127, 102181 and 999078 patches for these seed-1 cities).
std::size_t building_count_for(long element_target) {
  switch (element_target) {
    case 1000: return 8;
    case 10000: return 60;
    case 100000: return 600;
    case 1000000: return 6000;
    default: return static_cast<std::size_t>(std::max(1L, element_target * 6 / 1000));
  }
}

long environment_long(const char* name, long fallback) {
  const char* value = std::getenv(name);
  return value ? std::strtol(value, nullptr, 10) : fallback;
}

// 1 x 1 sample point and 32 rays per patch by default, so that the 10^6 city sets up in
// about half a minute. URBANRAY_BENCH_SAMPLE_GRID_N and URBANRAY_BENCH_RAYS_PER_POINT override
// them (e.g. 4 and 64, a run's defaults, for the factor density of a real run).
viewfactor::ViewFactorSettings physics_view_factor_settings() {
  viewfactor::ViewFactorSettings settings;
  settings.sample_grid_n = static_cast<int>(environment_long("URBANRAY_BENCH_SAMPLE_GRID_N", 1));
  settings.rays_per_point = static_cast<int>(environment_long("URBANRAY_BENCH_RAYS_PER_POINT", 32));
  return settings;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Bytes the process holds on the heap (arena plus mmapped blocks, glibc): the difference
// around a constructor is what it allocated, private members included.
std::size_t heap_bytes() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

template <typename T>
std::size_t vector_bytes(const std::vector<T>& values) {
  return values.capacity() * sizeof(T);
}

// One city with everything the timed steps read, built once per element-count target.
struct PhysicsCity {
  scene::Scene scene;
  mesh::Mesh mesh;
  mesh::ElementTable elements;
  std::unique_ptr<rt::RayTracer> tracer;
  viewfactor::ViewFactors view_factors;
  radiation::ElementSurfaces surfaces;

  radiation::ShortwaveSky shortwave_sky;  // Perez patch radiances included
  radiation::LongwaveSky longwave_sky;
  std::vector<sky::ForcingStep> forcing;  // the one step the energy balance is given
  std::unique_ptr<radiation::ShortwaveSolver> shortwave;
  std::unique_ptr<radiation::LongwaveSolver> longwave;

  // The per-element fields a run's pipeline holds (pipeline/run.cpp), and the energy model.
  std::unique_ptr<simulation::Simulation> simulation;
  simulation::Field<double> surface_temperature, sunlit, direct, diffuse, reflected, absorbed,
      shortwave_outgoing, longwave_incoming, longwave_outgoing;
  std::unique_ptr<energy::EnergyBalanceModel> energy;

  // Two surface-temperature fields ~1 K apart, for the longwave benchmark's alternate steps.
  std::vector<double> temperature_a_K, temperature_b_K;

  std::size_t view_factor_bytes = 0;       // held (vector capacities)
  std::size_t view_factor_used_bytes = 0;  // in use (vector sizes)
  std::size_t sample_point_bytes = 0;      // kept for the per-step shadow rays
  std::size_t radiation_bytes = 0;

  std::size_t element_count() const { return elements.elements.size(); }
  radiation::ShortwaveFields shortwave_fields() {
    simulation::FieldState& state = simulation->state();
    return {state.values(direct), state.values(diffuse), state.values(reflected),
            state.values(absorbed), state.values(shortwave_outgoing)};
  }
  simulation::StepContext step_context() const { return {0, 1, kStep_s, &forcing.front(), false}; }
};

// The view factors' arrays: sparse factors (CSR), sky view and beyond-domain fractions with
// their errors, and the Tregenza sky bins. `held` counts capacities, else sizes.
std::size_t view_factor_bytes_of(const viewfactor::ViewFactors& vf, bool held) {
  const auto bytes = [held](const auto& values) {
    return (held ? values.capacity() : values.size()) * sizeof(values[0]);
  };
  const viewfactor::ElementFactors& f = vf.factors;
  const viewfactor::SkyView& s = vf.sky;
  return bytes(f.row_start) + bytes(f.to_element) + bytes(f.factor) + bytes(f.factor_stderr) +
         bytes(s.sky_view_factor) + bytes(s.sky_view_stderr) + bytes(s.beyond_domain_fraction) +
         bytes(s.beyond_domain_stderr) + bytes(s.patch_start) + bytes(s.patch_id) +
         bytes(s.patch_weight);
}

std::size_t sample_point_bytes_of(const viewfactor::SamplePoints& samples) {
  return vector_bytes(samples.points) + vector_bytes(samples.first_point_of_patch) +
         vector_bytes(samples.points_per_element);
}

std::size_t field_state_bytes(const simulation::FieldState& state) {
  std::size_t bytes = 0;
  for (const auto& field : state.double_fields()) bytes += field.values.size() * sizeof(double);
  return bytes;
}

std::unique_ptr<PhysicsCity> build_city(long element_target) {
  const auto start = std::chrono::steady_clock::now();
  auto city = std::make_unique<PhysicsCity>();

  // Step 1: geometry, one element per patch, the ray tracer.
  city->scene =
      support::make_random_box_city(building_count_for(element_target), kSeed, kPatchSize_m);
  city->mesh = mesh::build_mesh(city->scene);
  city->elements = mesh::one_element_per_patch(city->mesh);
  city->tracer = rt::make_ray_tracer(rt::default_backend(), city->mesh);
  const std::size_t n = city->element_count();

  // Step 2: view factors (cheap settings) and the noon sun's sunlit fraction.
  const viewfactor::ViewFactorSettings settings = physics_view_factor_settings();
  city->view_factors =
      viewfactor::compute_view_factors(city->mesh, city->elements, *city->tracer, settings, kSeed);
  city->view_factor_bytes = view_factor_bytes_of(city->view_factors, true);
  city->view_factor_used_bytes = view_factor_bytes_of(city->view_factors, false);
  city->sample_point_bytes = sample_point_bytes_of(city->view_factors.samples);
  city->forcing = {noon_forcing()};
  const sky::ForcingStep& forcing = city->forcing.front();
  const Vec3 sun = viewfactor::sun_direction_of(forcing);
  // The noon sun's sunlit fraction, traced once (the shadow rays are not part of the timing).
  const std::vector<double> sunlit_fraction =
      viewfactor::sunlit_fractions(city->view_factors.samples, city->elements, *city->tracer,
                                   std::span<const Vec3>(&sun, 1))
          .fraction;

  // Step 3: the skies of the step (per step and independent of the element count).
  const materials::MaterialId ground = city->scene.ground->material;
  city->shortwave_sky = radiation::shortwave_sky(
      forcing, DiffuseSky::perez, radiation::TregenzaSkyQuadrature(sky::tregenza_patches()),
      materials::material_properties(ground).albedo);
  city->longwave_sky =
      radiation::longwave_sky(forcing, materials::material_properties(ground).emissivity);

  // Step 4: the radiation solvers, with what they and the element surfaces allocate.
  const std::size_t heap_before = heap_bytes();
  city->surfaces = radiation::element_surfaces(city->mesh, city->elements);
  city->shortwave = std::make_unique<radiation::ShortwaveSolver>(
      city->surfaces, city->view_factors.sky, city->view_factors.factors);
  city->longwave = std::make_unique<radiation::LongwaveSolver>(
      city->surfaces, city->view_factors.sky, city->view_factors.factors);
  city->radiation_bytes = heap_bytes() - heap_before + sizeof(radiation::ShortwaveSolver) +
                          sizeof(radiation::LongwaveSolver);

  // Step 5: the field state of a run and the energy-balance model over it.
  city->simulation = std::make_unique<simulation::Simulation>(city->mesh, n, *city->tracer,
                                                              city->forcing, kStep_s);
  simulation::FieldState& state = city->simulation->state();
  city->surface_temperature = state.add<double>("surface_temperature", "K");
  city->sunlit = state.add<double>("sunlit_fraction", "");
  city->direct = state.add<double>("direct_shortwave", "W/m2");
  city->diffuse = state.add<double>("diffuse_shortwave", "W/m2");
  city->reflected = state.add<double>("reflected_shortwave", "W/m2");
  city->absorbed = state.add<double>("absorbed_shortwave", "W/m2");
  city->shortwave_outgoing = state.add<double>("outgoing_shortwave", "W/m2");
  city->longwave_incoming = state.add<double>("incoming_longwave", "W/m2");
  city->longwave_outgoing = state.add<double>("outgoing_longwave", "W/m2");
  std::copy(sunlit_fraction.begin(), sunlit_fraction.end(), state.values(city->sunlit).begin());
  city->energy = std::make_unique<energy::EnergyBalanceModel>(
      city->elements, city->surface_temperature, city->absorbed, city->longwave_incoming,
      energy::EnergyBalanceSettings{});
  city->energy->setup(*city->simulation);
  city->energy->initialise(*city->simulation);

  // Step 6: one step of each, so every benchmark starts from a state a run would have.
  city->shortwave->solve(city->shortwave_sky, state.values(city->sunlit), city->shortwave_fields());
  city->longwave->solve(city->longwave_sky, state.values(city->surface_temperature),
                        state.values(city->longwave_incoming),
                        state.values(city->longwave_outgoing));
  city->energy->step(*city->simulation, city->step_context());

  // Surface temperatures for the longwave benchmark: 290-320 K, and the same +1 K (a
  // 10-minute step's change in the afternoon sun), from a fixed seed.
  std::mt19937_64 random(kSeed);
  std::uniform_real_distribution<double> temperature_K(290.0, 320.0);
  city->temperature_a_K.resize(n);
  for (double& t : city->temperature_a_K) t = temperature_K(random);
  city->temperature_b_K = city->temperature_a_K;
  for (double& t : city->temperature_b_K) t += 1.0;

  const double per_element = 1.0 / static_cast<double>(n);
  std::fprintf(stderr,
               "physics city of %zu boxes: %zu elements, %zu factor entries (%.1f per element), "
               "%llu view-factor rays (%d x %d points, %d rays each); set up in %.1f s; bytes per "
               "element: view factors %.0f held / %.0f used (sky bins %.0f), sample points %.0f\n",
               city->scene.buildings.size(), n, city->view_factors.factors.entry_count(),
               static_cast<double>(city->view_factors.factors.entry_count()) * per_element,
               static_cast<unsigned long long>(city->view_factors.rays_traced),
               settings.sample_grid_n, settings.sample_grid_n, settings.rays_per_point,
               seconds_since(start), static_cast<double>(city->view_factor_bytes) * per_element,
               static_cast<double>(city->view_factor_used_bytes) * per_element,
               static_cast<double>(vector_bytes(city->view_factors.sky.patch_start) +
                                   vector_bytes(city->view_factors.sky.patch_id) +
                                   vector_bytes(city->view_factors.sky.patch_weight)) *
                   per_element,
               static_cast<double>(city->sample_point_bytes) * per_element);
  return city;
}

// The city of one target, kept while benchmarks of that target run (they are registered
// size by size, so only one city is alive at a time).
PhysicsCity& physics_city(long element_target) {
  static long cached_target = 0;
  static std::unique_ptr<PhysicsCity> city;
  if (!city || cached_target != element_target) {
    city.reset();
    city = build_city(element_target);
    cached_target = element_target;
  }
  return *city;
}

// Counters common to every step benchmark. Sweep counts are per step (averaged).
void report(benchmark::State& state, const PhysicsCity& city, double shortwave_sweeps,
            double longwave_sweeps) {
  const auto n = static_cast<double>(city.element_count());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(city.element_count()));
  state.counters["elements"] = n;
  state.counters["factor_entries"] = static_cast<double>(city.view_factors.factors.entry_count());
  if (shortwave_sweeps > 0.0) {
    state.counters["sw_sweeps"] =
        benchmark::Counter(shortwave_sweeps, benchmark::Counter::kAvgIterations);
  }
  if (longwave_sweeps > 0.0) {
    state.counters["lw_sweeps"] =
        benchmark::Counter(longwave_sweeps, benchmark::Counter::kAvgIterations);
  }
  state.counters["B_per_el_vf_held"] = static_cast<double>(city.view_factor_bytes) / n;
  state.counters["B_per_el_vf_used"] = static_cast<double>(city.view_factor_used_bytes) / n;
  state.counters["B_per_el_samples"] = static_cast<double>(city.sample_point_bytes) / n;
  state.counters["B_per_el_radiation"] = static_cast<double>(city.radiation_bytes) / n;
  state.counters["B_per_el_conduction"] = static_cast<double>(city.energy->solver_bytes()) / n;
  state.counters["B_per_el_fields"] =
      static_cast<double>(field_state_bytes(city.simulation->state())) / n;
}

void BM_Shortwave_Step(benchmark::State& state) {
  PhysicsCity& city = physics_city(state.range(0));
  const radiation::ShortwaveFields fields = city.shortwave_fields();
  const std::span<const double> sunlit = city.simulation->state().values(city.sunlit);
  double sweeps = 0.0;
  for (auto _ : state) {
    const radiation::ExchangeResult result =
        city.shortwave->solve(city.shortwave_sky, sunlit, fields);
    UR_CHECK(result.converged, "the shortwave reflections converge");
    sweeps += result.iterations;
    benchmark::DoNotOptimize(fields.absorbed_W_m2.data());
  }
  report(state, city, sweeps, 0.0);
}

void BM_Longwave_Step(benchmark::State& state) {
  PhysicsCity& city = physics_city(state.range(0));
  simulation::FieldState& fields = city.simulation->state();
  const std::span<double> incoming = fields.values(city.longwave_incoming);
  const std::span<double> outgoing = fields.values(city.longwave_outgoing);
  // Alternate steps between two temperature fields 1 K apart, so each solve starts from the
  // other's solution: the warm start a run's step has (the solver reuses the last L_in).
  bool use_a = true;
  double sweeps = 0.0;
  for (auto _ : state) {
    const std::vector<double>& temperature_K = use_a ? city.temperature_a_K : city.temperature_b_K;
    use_a = !use_a;
    const radiation::ExchangeResult result =
        city.longwave->solve(city.longwave_sky, temperature_K, incoming, outgoing);
    UR_CHECK(result.converged, "the longwave exchange converges");
    sweeps += result.iterations;
    benchmark::DoNotOptimize(incoming.data());
  }
  // The state's incoming longwave is the energy balance's input: leave it consistent with
  // the state's own temperatures for the benchmarks that follow.
  city.longwave->solve(city.longwave_sky, fields.values(city.surface_temperature), incoming,
                       outgoing);
  report(state, city, 0.0, sweeps);
}

void BM_EnergyBalance_Step(benchmark::State& state) {
  PhysicsCity& city = physics_city(state.range(0));
  const simulation::StepContext step = city.step_context();
  for (auto _ : state) {
    city.energy->step(*city.simulation, step);
    benchmark::DoNotOptimize(city.simulation->state().values(city.surface_temperature).data());
  }
  report(state, city, 0.0, 0.0);
}

void BM_PhysicsStep(benchmark::State& state) {
  PhysicsCity& city = physics_city(state.range(0));
  simulation::FieldState& fields = city.simulation->state();
  const radiation::ShortwaveFields shortwave = city.shortwave_fields();
  const std::span<const double> sunlit = fields.values(city.sunlit);
  const std::span<const double> temperature_K = fields.values(city.surface_temperature);
  const std::span<double> incoming = fields.values(city.longwave_incoming);
  const std::span<double> outgoing = fields.values(city.longwave_outgoing);
  const simulation::StepContext step = city.step_context();
  double shortwave_sweeps = 0.0;
  double longwave_sweeps = 0.0;
  for (auto _ : state) {
    // The pipeline's order: shortwave, longwave from the last step's temperatures, balance.
    const radiation::ExchangeResult sw =
        city.shortwave->solve(city.shortwave_sky, sunlit, shortwave);
    const radiation::ExchangeResult lw =
        city.longwave->solve(city.longwave_sky, temperature_K, incoming, outgoing);
    UR_CHECK(sw.converged && lw.converged, "the exchange solves converge");
    city.energy->step(*city.simulation, step);
    shortwave_sweeps += sw.iterations;
    longwave_sweeps += lw.iterations;
    benchmark::DoNotOptimize(temperature_K.data());
  }
  report(state, city, shortwave_sweeps, longwave_sweeps);
}

// The per-step sky of the shortwave model (Perez radiance of the 145 Tregenza patches):
// independent of the element count, timed once to show it is negligible.
void BM_ShortwaveSky_Perez(benchmark::State& state) {
  const sky::ForcingStep forcing = noon_forcing();
  const radiation::TregenzaSkyQuadrature quadrature(sky::tregenza_patches());
  for (auto _ : state) {
    radiation::ShortwaveSky sky =
        radiation::shortwave_sky(forcing, DiffuseSky::perez, quadrature, 0.12);
    benchmark::DoNotOptimize(sky.patch_radiance_W_m2_sr.data());
  }
}

void add(const char* name, void (*function)(benchmark::State&), long element_target) {
  // Multithreaded inside each call (TBB): wall-clock time is the measure; the CPU column is
  // the whole process's, so CPU / wall is the parallelism the step got.
  benchmark::RegisterBenchmark(name, function)
      ->Arg(element_target)
      ->MeasureProcessCPUTime()
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}

}  // namespace
}  // namespace urbanray::bench

int main(int argc, char** argv) {
  using namespace urbanray::bench;
  // URBANRAY_BENCH_THREADS=n caps TBB at n threads (as in urbanray_bench_rt).
  std::unique_ptr<tbb::global_control> thread_limit;
  if (const char* threads = std::getenv("URBANRAY_BENCH_THREADS")) {
    thread_limit = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism,
        static_cast<std::size_t>(std::max(1L, std::strtol(threads, nullptr, 10))));
  }
  // URBANRAY_BENCH_MAX_ELEMENTS=n leaves out the cities above n elements (10^6 by default).
  const long max_elements = environment_long("URBANRAY_BENCH_MAX_ELEMENTS", 1000000);
  benchmark::RegisterBenchmark("BM_ShortwaveSky_Perez", BM_ShortwaveSky_Perez)
      ->Unit(benchmark::kMicrosecond);
  // Size by size, so that one city is alive at a time (physics_city).
  for (const long target : {1000L, 10000L, 100000L, 1000000L}) {
    if (target > max_elements) break;
    add("BM_Shortwave_Step", BM_Shortwave_Step, target);
    add("BM_Longwave_Step", BM_Longwave_Step, target);
    add("BM_EnergyBalance_Step", BM_EnergyBalance_Step, target);
    add("BM_PhysicsStep", BM_PhysicsStep, target);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
