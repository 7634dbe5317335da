#include "bench_cities.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

#include "rt/ray_tracer_factory.h"
#include "support/random_city.h"
#include "support/ray_generators.h"

namespace urbanray::bench {
namespace {

constexpr std::uint64_t kSeed = 1;
constexpr std::size_t kWallRayCount = std::size_t{1} << 20;
constexpr std::size_t kImageSide = 1024;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::unique_ptr<BenchCity> build_city(std::size_t building_count) {
  const auto start = std::chrono::steady_clock::now();
  auto city = std::make_unique<BenchCity>();
  const double patch_size_m = building_count <= 4 ? 1.0 : 5.0;
  city->scene = support::make_random_box_city(building_count, kSeed, patch_size_m);
  city->mesh = mesh::build_mesh(city->scene);
  city->wall_rays = support::hemisphere_rays_from_walls(city->mesh, kWallRayCount, kSeed);
  // Looking down at the city centre from beyond its south-west corner.
  const double half_side_m = city->scene.ground->x1_m;
  city->camera_rays = support::camera_rays(
      {-0.8 * half_side_m, -0.6 * half_side_m, std::max(60.0, 0.4 * half_side_m)}, {0, 0, 0},
      kImageSide, kImageSide, 50.0);
  std::fprintf(stderr, "city of %zu boxes: %zu patches, %zu primitives, built in %.1f s\n",
               building_count, city->mesh.patches.size(), city->mesh.primitives.size(),
               seconds_since(start));
  return city;
}

}  // namespace

const BenchCity& bench_city(std::size_t building_count) {
  static std::map<std::size_t, std::unique_ptr<BenchCity>> cities;
  auto& city = cities[building_count];
  if (!city) city = build_city(building_count);
  return *city;
}

const rt::RayTracer& bench_tracer(std::size_t building_count) {
  static std::map<std::size_t, std::unique_ptr<rt::RayTracer>> tracers;
  auto& tracer = tracers[building_count];
  if (!tracer) tracer = rt::make_ray_tracer(rt::default_backend(), bench_city(building_count).mesh);
  return *tracer;
}

}  // namespace urbanray::bench
