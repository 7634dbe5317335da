#include "mesh/mesh_test_scenes.h"

#include <cmath>
#include <numbers>
#include <random>

#include "materials/material_catalog.h"

namespace urbanray::mesh::testing {

scene::Building box_building(int id, Vec2 corner_m, double length_m, double width_m,
                             double height_m, double rotation_deg, double base_height_m) {
  const double a = rotation_deg * std::numbers::pi / 180.0;
  const Vec2 along{std::cos(a), std::sin(a)};
  const Vec2 across{-std::sin(a), std::cos(a)};
  scene::Building building = footprint_building(
      id,
      {corner_m, corner_m + along * length_m, corner_m + along * length_m + across * width_m,
       corner_m + across * width_m},
      height_m, base_height_m);
  building.roof_u_axis_deg = rotation_deg;
  return building;
}

scene::Building footprint_building(int id, std::vector<Vec2> footprint_m, double height_m,
                                   double base_height_m) {
  const auto& catalog = materials::MaterialCatalog::builtin();
  scene::Building building;
  building.id = id;
  building.footprint_m = std::move(footprint_m);
  building.height_m = height_m;
  building.base_height_m = base_height_m;
  building.wall_material = catalog.default_wall();
  building.roof_material = catalog.default_roof();
  return building;
}

scene::Ground ground(double x0_m, double y0_m, double x1_m, double y1_m) {
  scene::Ground g;
  g.material = materials::MaterialCatalog::builtin().default_ground();
  g.x0_m = x0_m;
  g.y0_m = y0_m;
  g.x1_m = x1_m;
  g.y1_m = y1_m;
  return g;
}

scene::Surface surface(std::string name, std::vector<Vec3> polygon_m) {
  scene::Surface s;
  s.name = std::move(name);
  s.material = materials::MaterialCatalog::builtin().default_surface();
  s.polygon_m = std::move(polygon_m);
  return s;
}

scene::Scene make_scene(double patch_size_m, std::vector<scene::Building> buildings,
                        std::vector<scene::Surface> surfaces,
                        std::optional<scene::Ground> ground_rectangle) {
  scene::Scene scene;
  scene.name = "mesh-test";
  scene.settings.patch_size_m = patch_size_m;
  scene.buildings = std::move(buildings);
  scene.surfaces = std::move(surfaces);
  scene.ground = std::move(ground_rectangle);
  return scene;
}

std::vector<Vec2> random_star_polygon(std::uint64_t seed, std::size_t vertex_count, Vec2 center,
                                      double radius_m) {
  // Stratified angles: vertex i in [i + 0.05, i + 0.95] * 2 pi / n, so consecutive angles are
  // less than pi apart (for n >= 4; a triangle is simple anyway) and the polygon is simple and
  // star-shaped about the centre.
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(0.05, 0.95);
  std::uniform_real_distribution<double> radius(0.2 * radius_m, radius_m);
  const double sector = 2.0 * std::numbers::pi / static_cast<double>(vertex_count);
  std::vector<Vec2> polygon;
  for (std::size_t i = 0; i < vertex_count; ++i) {
    const double a = (static_cast<double>(i) + jitter(rng)) * sector;
    const double r = radius(rng);
    polygon.push_back(center + Vec2{std::cos(a), std::sin(a)} * r);
  }
  return polygon;
}

}  // namespace urbanray::mesh::testing
