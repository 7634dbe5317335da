// The renderer's speed (issue 6: "a 1280x720 visual frame, one sample per pixel, sun shadows,
// of a 1,000-building city in under 0.07 s on 2 cores"), and how it scales:
//   BM_Render_Visual/W/H/N   Renderer::render_visual, 1 sample per pixel, the sun at 40 deg
//                            elevation: W x H pixels of a city of N buildings
//   BM_Render_Field/W/H/N    Renderer::render_field of one value per patch (detail off), 1 spp
// The city is support::make_random_box_city (5 m patches) made pseudo-urban: every building
// gets one of the shipped building types at random in equal shares (scene::assign_city, the
// algorithm of <cityConfiguration>), so walls are windowed and textured and the layout lookup
// and texture fetches are part of the time. The camera stands beyond the city's south-west
// corner looking down over it, so that nearly every pixel sees a building or the ground.
// Counters: ms per frame (the time), Mrays_per_s (camera and shadow rays, counted by a
// RayTracer that forwards to the default backend), hit_share (camera rays that hit), and
// shadow_rays per frame. Time is wall-clock (the renderer is parallel inside each call); CPU is
// the whole process's CPU time (all threads), which other load on the machine disturbs less.
// URBANRAY_BENCH_THREADS=n caps TBB at n threads; URBANRAY_BENCH_IMAGES=dir writes each
// benchmark's last frame to dir/<name>.png (to look at, or to compare two builds' pictures).
// docs/rendering.md ("Speed") has the numbers.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "materials/building_type_registry.h"
#include "mesh/element.h"
#include "mesh/merged_primitives.h"
#include "mesh/mesh.h"
#include "render/renderer.h"
#include "rt/ray_tracer_factory.h"
#include "scene/city_assignment.h"
#include "sky/perez_sky.h"
#include "support/random_city.h"

namespace urbanray::bench {
namespace {

constexpr std::uint64_t kSeed = 1;
constexpr double kPatchSize_m = 5.0;
constexpr double kSunElevation_deg = 40.0;
constexpr double kSunAzimuth_deg = 200.0;  // a little west of south: east and west walls differ

// Forwards every call to a backend and counts the rays, so that the benchmark reports rays
// per second without the renderer knowing. One atomic add per batch: negligible.
class CountingRayTracer final : public rt::RayTracer {
 public:
  explicit CountingRayTracer(const rt::RayTracer& inner) : inner_(inner) {}

  std::string_view backend_name() const override { return inner_.backend_name(); }
  void intersect(std::span<const rt::Ray> rays, std::span<rt::Hit> hits,
                 rt::Coherence coherence) const override {
    intersected_.fetch_add(rays.size(), std::memory_order_relaxed);
    inner_.intersect(rays, hits, coherence);
    if (!count_hits_) return;
    std::size_t hit_count = 0;
    for (const rt::Hit& hit : hits) hit_count += hit.hit() ? 1 : 0;
    hits_.fetch_add(hit_count, std::memory_order_relaxed);
  }
  void occluded(std::span<const rt::Ray> rays, std::span<std::uint8_t> occluded,
                rt::Coherence coherence) const override {
    occlusion_tested_.fetch_add(rays.size(), std::memory_order_relaxed);
    inner_.occluded(rays, occluded, coherence);
  }

  // Counting hits reads every hit again: on for one untimed frame only.
  void reset(bool count_hits) {
    count_hits_ = count_hits;
    intersected_ = 0;
    hits_ = 0;
    occlusion_tested_ = 0;
  }
  std::size_t intersected() const { return intersected_; }
  std::size_t hits() const { return hits_; }
  std::size_t occlusion_tested() const { return occlusion_tested_; }

 private:
  const rt::RayTracer& inner_;
  bool count_hits_ = false;
  mutable std::atomic<std::size_t> intersected_{0}, hits_{0}, occlusion_tested_{0};
};

struct City {
  scene::Scene scene;
  mesh::Mesh mesh;
  std::unique_ptr<rt::RayTracer> tracer;         // over the mesh's own primitives
  std::unique_ptr<rt::RayTracer> merged_tracer;  // over the merged ones, as urbanray render's
  std::size_t merged_primitives = 0;
  mesh::ElementTable elements;
  std::vector<double> element_values;  // per element: the height of its patch's centre
};

// Every building gets a shipped type, equal shares, drawn at random (seeded).
void assign_types(scene::Scene& scene) {
  const materials::BuildingTypeRegistry& registry = materials::BuildingTypeRegistry::standard();
  std::vector<scene::CityBuilding> buildings(scene.buildings.size());
  for (std::size_t b = 0; b < buildings.size(); ++b)
    buildings[b].height_m = scene.buildings[b].height_m;
  std::vector<scene::CityTypeShare> shares(registry.size());
  for (std::size_t g = 0; g < shares.size(); ++g) {
    shares[g].type = g;
    shares[g].percent = 100.0 / static_cast<double>(shares.size());
  }
  const scene::CityAssignment assignment = scene::assign_city(buildings, shares, kSeed);
  scene.building_types = &registry;
  for (std::size_t b = 0; b < scene.buildings.size(); ++b) {
    const materials::BuildingTypeId id{static_cast<std::uint16_t>(*assignment.type_of_building[b])};
    scene.buildings[b].building_type = id;
    scene.buildings[b].wall_material = registry.type(id).base_material;
    scene.buildings[b].roof_material = registry.type(id).roof_material;
  }
}

const City& city(std::size_t building_count) {
  static std::map<std::size_t, std::unique_ptr<City>> cities;
  auto& c = cities[building_count];
  if (!c) {
    c = std::make_unique<City>();
    c->scene = support::make_random_box_city(building_count, kSeed, kPatchSize_m);
    assign_types(c->scene);
    c->mesh = mesh::build_mesh(c->scene);
    c->tracer = rt::make_ray_tracer(rt::default_backend(), c->mesh);
    c->merged_tracer =
        rt::make_ray_tracer(rt::default_backend(), c->mesh, rt::PrimitiveSet::merged);
    c->merged_primitives = mesh::merge_primitives(c->mesh).primitives.size();
    c->elements = mesh::one_element_per_patch(c->mesh);
    c->element_values.reserve(c->elements.elements.size());
    for (const mesh::Element& element : c->elements.elements) {
      c->element_values.push_back(c->mesh.patches[element.patch_id].centroid_m.z);
    }
  }
  return *c;
}

// Beyond the south-west corner, looking down at the centre (as bench_cities.h's camera), a
// little lower so that the view stays on the city.
render::Camera camera_over(const City& c, int width, int height) {
  const double half_side_m = c.scene.ground->x1_m;
  render::Camera camera;
  camera.eye = {-0.8 * half_side_m, -0.6 * half_side_m, std::max(200.0, 0.5 * half_side_m)};
  camera.look_at = {0.0, 0.0, 0.0};
  camera.fov_deg = 45.0;
  camera.width = width;
  camera.height = height;
  return camera;
}

// The frame to dir/<mode>_<w>x<h>_<buildings>.png when URBANRAY_BENCH_IMAGES=dir is set.
void keep_image(const benchmark::State& state, const std::string& mode,
                const materials::Image& image) {
  const char* dir = std::getenv("URBANRAY_BENCH_IMAGES");
  if (dir == nullptr) return;
  const std::string name = mode + "_" + std::to_string(state.range(0)) + "x" +
                           std::to_string(state.range(1)) + "_" + std::to_string(state.range(2));
  image.write_png(std::filesystem::path(dir) / (name + ".png"));
}

// Runs render() once untimed, to count the camera rays that hit, then times it; the counters.
template <typename Render>
void time_frames(benchmark::State& state, const std::string& mode, CountingRayTracer& counter,
                 const Render& render) {
  counter.reset(true);
  render();
  const double hit_share = static_cast<double>(counter.hits()) /
                           static_cast<double>(std::max<std::size_t>(1, counter.intersected()));
  counter.reset(false);
  materials::Image image;
  for (auto _ : state) {
    image = render();
    benchmark::DoNotOptimize(image.width());
  }
  const auto frames = static_cast<double>(state.iterations());
  const double rays = static_cast<double>(counter.intersected() + counter.occlusion_tested());
  state.counters["Mrays_per_s"] = benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsRate);
  state.counters["hit_share"] = hit_share;
  state.counters["shadow_rays"] = static_cast<double>(counter.occlusion_tested()) / frames;
  const City& c = city(static_cast<std::size_t>(state.range(2)));
  state.counters["patches"] = static_cast<double>(c.mesh.patches.size());
  state.counters["primitives"] =
      static_cast<double>(state.range(3) != 0 ? c.merged_primitives : c.mesh.primitives.size());
  keep_image(state, mode, image);
}

void BM_Render_Visual(benchmark::State& state) {
  const City& c = city(static_cast<std::size_t>(state.range(2)));
  CountingRayTracer counter(state.range(3) != 0 ? *c.merged_tracer : *c.tracer);
  const render::Renderer renderer(c.mesh, counter);
  const render::Camera camera =
      camera_over(c, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  render::VisualSettings settings;
  settings.sun_direction = sky::direction_from_angles(90.0 - kSunElevation_deg, kSunAzimuth_deg);
  settings.samples_per_pixel = 1;
  settings.seed = kSeed;
  time_frames(state, "visual", counter, [&] { return renderer.render_visual(camera, settings); });
}

void BM_Render_Field(benchmark::State& state) {
  const City& c = city(static_cast<std::size_t>(state.range(2)));
  CountingRayTracer counter(state.range(3) != 0 ? *c.merged_tracer : *c.tracer);
  const render::Renderer renderer(c.mesh, counter);
  const render::Camera camera =
      camera_over(c, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  render::FieldSettings settings;
  settings.samples_per_pixel = 1;
  settings.seed = kSeed;
  settings.label = "height";
  settings.unit = "m";
  time_frames(state, "field", counter, [&] {
    return renderer.render_field(camera, c.element_values, c.elements, settings);
  });
}

void add(const char* name, void (*function)(benchmark::State&), long width, long height,
         long building_count, long merged = 1) {
  benchmark::RegisterBenchmark(name, function)
      ->Args({width, height, building_count, merged})
      ->ArgNames({"w", "h", "buildings", "merged"})
      ->UseRealTime()
      ->MeasureProcessCPUTime()
      // With --benchmark_repetitions: the least time, the one least disturbed by other load.
      ->ComputeStatistics(
          "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); })
      ->Unit(benchmark::kMillisecond);
}

}  // namespace
}  // namespace urbanray::bench

int main(int argc, char** argv) {
  using urbanray::bench::add;
  using urbanray::bench::BM_Render_Field;
  using urbanray::bench::BM_Render_Visual;
  std::unique_ptr<tbb::global_control> thread_limit;
  if (const char* threads = std::getenv("URBANRAY_BENCH_THREADS")) {
    thread_limit = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism,
        static_cast<std::size_t>(std::max(1L, std::strtol(threads, nullptr, 10))));
  }
  // The goal first: 1280 x 720 of 1,000 buildings, visual and false colour.
  add("Render_Visual", BM_Render_Visual, 1280, 720, 1000);
  add("Render_Field", BM_Render_Field, 1280, 720, 1000);
  // The same over the mesh's own primitives (632k quads instead of the merged 46k).
  add("Render_Visual", BM_Render_Visual, 1280, 720, 1000, 0);
  add("Render_Field", BM_Render_Field, 1280, 720, 1000, 0);
  // Image size, 1,000 buildings.
  for (const auto& [w, h] : {std::pair{320L, 180L}, {640L, 360L}, {1920L, 1080L}}) {
    add("Render_Visual", BM_Render_Visual, w, h, 1000);
  }
  // Building count, 1280 x 720.
  for (const long buildings : {10L, 100L, 10000L}) {
    add("Render_Visual", BM_Render_Visual, 1280, 720, buildings);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
