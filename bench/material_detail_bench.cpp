// The cost of material detail (issue 5, "Evidence"): the same random box city with every
// building given a building type (the shipped types in turn), run with one element per patch
// (detail off, argument 0) and with one element per material of the windows' layout (detail
// on, argument 1):
//   BM_MaterialDetail_Elements     building the element table (the layout sampled 32 x 32 per
//                                  patch when on)
//   BM_MaterialDetail_ViewFactors  compute_view_factors, 2 x 2 points x 32 rays per patch
//   BM_MaterialDetail_SunStep      a step's sun rays: shadow rays, and the glass's mirror rays
//   BM_MaterialDetail_Radiation    a step's shortwave and longwave solves
// Counters: elements, elements_per_patch, factor_entries. The energy balance costs the same
// per element either way (docs/performance.md), so its share scales with `elements`.
// docs/material-detail.md has the numbers.
#include <benchmark/benchmark.h>

#include <memory>
#include <span>
#include <vector>

#include "materials/building_type_registry.h"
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
#include "sky/forcing.h"
#include "sky/perez_sky.h"
#include "support/random_city.h"
#include "viewfactor/specular_sun.h"
#include "viewfactor/sunlit_fraction.h"
#include "viewfactor/view_factor_model.h"
#include "viewfactor/view_factors.h"

namespace urbanray::bench {
namespace {

constexpr std::uint64_t kSeed = 1;
constexpr std::size_t kBuildings = 60;
constexpr double kPatchSize_m = 3.0;

// The noon sun a little west of south, so east and west walls differ.
sky::ForcingStep noon() { return noon_forcing(200.0); }

viewfactor::ViewFactorSettings cheap_settings() {
  viewfactor::ViewFactorSettings settings;
  settings.sample_grid_n = 2;
  settings.rays_per_point = 32;
  return settings;
}

// The city, its mesh and tracer: shared by both arguments.
struct City {
  scene::Scene scene;
  mesh::Mesh mesh;
  std::unique_ptr<rt::RayTracer> tracer;
};

const City& city() {
  static const std::unique_ptr<City> instance = [] {
    auto c = std::make_unique<City>();
    c->scene = support::make_random_box_city(kBuildings, kSeed, kPatchSize_m);
    const materials::BuildingTypeRegistry& types = materials::BuildingTypeRegistry::standard();
    c->scene.building_types = &types;
    for (std::size_t b = 0; b < c->scene.buildings.size(); ++b) {
      const materials::BuildingTypeId id{static_cast<std::uint16_t>(b % types.size())};
      c->scene.buildings[b].building_type = id;
      c->scene.buildings[b].wall_material = types.type(id).base_material;
      c->scene.buildings[b].roof_material = types.type(id).roof_material;
    }
    c->mesh = mesh::build_mesh(c->scene);
    c->tracer = rt::make_ray_tracer(rt::default_backend(), c->mesh);
    return c;
  }();
  return *instance;
}

mesh::ElementTable elements_of(bool detail) {
  return detail ? mesh::detailed_elements(city().mesh) : mesh::one_element_per_patch(city().mesh);
}

// Everything one argument's steps read.
struct Prepared {
  mesh::ElementTable elements;
  viewfactor::ViewFactors view_factors;
  radiation::ElementSurfaces surfaces;
};

const Prepared& prepared(bool detail) {
  static std::unique_ptr<Prepared> cache[2];
  auto& p = cache[detail ? 1 : 0];
  if (!p) {
    p = std::make_unique<Prepared>();
    p->elements = elements_of(detail);
    p->view_factors = viewfactor::compute_view_factors(city().mesh, p->elements, *city().tracer,
                                                       cheap_settings(), kSeed);
    p->surfaces = radiation::element_surfaces(city().mesh, p->elements);
  }
  return *p;
}

void count(benchmark::State& state, const mesh::ElementTable& elements) {
  state.counters["elements"] = static_cast<double>(elements.elements.size());
  state.counters["elements_per_patch"] = static_cast<double>(elements.elements.size()) /
                                         static_cast<double>(city().mesh.patches.size());
}

void BM_MaterialDetail_Elements(benchmark::State& state) {
  const bool detail = state.range(0) != 0;
  std::size_t n = 0;
  for (auto _ : state) {
    const mesh::ElementTable elements = elements_of(detail);
    n = elements.elements.size();
    benchmark::DoNotOptimize(elements.elements.data());
  }
  state.SetItemsProcessed(
      static_cast<std::int64_t>(state.iterations() * city().mesh.patches.size()));
  state.counters["elements"] = static_cast<double>(n);
}

void BM_MaterialDetail_ViewFactors(benchmark::State& state) {
  const bool detail = state.range(0) != 0;
  const Prepared& p = prepared(detail);
  std::uint64_t rays = 0;
  for (auto _ : state) {
    const auto vf = viewfactor::compute_view_factors(city().mesh, p.elements, *city().tracer,
                                                     cheap_settings(), kSeed);
    rays += vf.rays_traced;
    benchmark::DoNotOptimize(vf.sky.sky_view_factor.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(rays));
  count(state, p.elements);
  state.counters["factor_entries"] = static_cast<double>(p.view_factors.factors.entry_count());
}

void BM_MaterialDetail_SunStep(benchmark::State& state) {
  const bool detail = state.range(0) != 0;
  const Prepared& p = prepared(detail);
  const Vec3 sun = viewfactor::sun_direction_of(noon());
  const viewfactor::SpecularSunReflection mirror(p.view_factors.samples, p.elements,
                                                 p.surfaces.specular_reflectance);
  std::vector<double> per_dni(p.elements.elements.size());
  std::uint64_t rays = 0;
  for (auto _ : state) {
    const auto lit = viewfactor::sunlit_fractions(p.view_factors.samples, p.elements,
                                                  *city().tracer, std::span<const Vec3>(&sun, 1));
    rays += lit.rays_traced + mirror.trace(*city().tracer, sun, per_dni);
    benchmark::DoNotOptimize(per_dni.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(rays));
  count(state, p.elements);
}

void BM_MaterialDetail_Radiation(benchmark::State& state) {
  const bool detail = state.range(0) != 0;
  const Prepared& p = prepared(detail);
  const std::size_t n = p.elements.elements.size();
  const Vec3 sun = viewfactor::sun_direction_of(noon());
  const std::vector<double> sunlit =
      viewfactor::sunlit_fractions(p.view_factors.samples, p.elements, *city().tracer,
                                   std::span<const Vec3>(&sun, 1))
          .fraction;
  std::vector<double> per_dni(n);
  viewfactor::SpecularSunReflection(p.view_factors.samples, p.elements,
                                    p.surfaces.specular_reflectance)
      .trace(*city().tracer, sun, per_dni);
  const double ground_albedo = materials::material_properties(city().scene.ground->material).albedo;
  const radiation::ShortwaveSky sky = radiation::shortwave_sky(
      noon(), DiffuseSky::perez, radiation::TregenzaSkyQuadrature(sky::tregenza_patches()),
      ground_albedo);
  const radiation::LongwaveSky longwave_sky = radiation::longwave_sky(
      noon(), materials::material_properties(city().scene.ground->material).emissivity);
  radiation::ShortwaveSolver shortwave(p.surfaces, p.view_factors.sky, p.view_factors.factors);
  radiation::LongwaveSolver longwave(p.surfaces, p.view_factors.sky, p.view_factors.factors);
  std::vector<double> direct(n), diffuse(n), reflected(n), absorbed(n), outgoing(n), mirrored(n);
  std::vector<double> temperature_K(n, 300.0), incoming(n, 0.0), emitted(n, 0.0);
  for (auto _ : state) {
    shortwave.solve(sky, sunlit, {direct, diffuse, reflected, absorbed, outgoing, mirrored},
                    per_dni);
    longwave.solve(longwave_sky, temperature_K, incoming, emitted);
    benchmark::DoNotOptimize(absorbed.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  count(state, p.elements);
}

BENCHMARK(BM_MaterialDetail_Elements)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MaterialDetail_ViewFactors)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_MaterialDetail_SunStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MaterialDetail_Radiation)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace urbanray::bench

BENCHMARK_MAIN();
