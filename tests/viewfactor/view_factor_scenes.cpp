#include "view_factor_scenes.h"

#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "materials/material_catalog.h"
#include "rt/ray_tracer_factory.h"

namespace urbanray::viewfactor::testing {

scene::Surface surface(std::string name, std::vector<Vec3> polygon_m) {
  scene::Surface s;
  s.name = std::move(name);
  s.material = materials::MaterialCatalog::builtin().default_surface();
  s.polygon_m = std::move(polygon_m);
  return s;
}

scene::Scene scene_of(std::vector<scene::Surface> surfaces, double patch_size_m) {
  scene::Scene scene;
  scene.name = "viewfactor-test";
  scene.settings.patch_size_m = patch_size_m;
  scene.surfaces = std::move(surfaces);
  return scene;
}

Prepared prepare(const scene::Scene& scene) {
  Prepared prepared;
  prepared.mesh = std::make_unique<mesh::Mesh>(mesh::build_mesh(scene));
  prepared.elements = mesh::one_element_per_patch(*prepared.mesh);
  prepared.tracer = rt::make_ray_tracer(rt::default_backend(), *prepared.mesh);
  return prepared;
}

scene::Scene opposed_unit_squares(double patch_size_m) {
  return scene_of({surface("bottom", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}),
                   surface("top", {{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}})},
                  patch_size_m);
}

scene::Scene perpendicular_unit_squares(double patch_size_m) {
  return scene_of({surface("floor", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}),
                   surface("wall", {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}})},
                  patch_size_m);
}

scene::Scene street_canyon(double width_m, double height_m, double length_m, double patch_size_m) {
  const double w = width_m;
  const double h = height_m;
  const double l = length_m;
  return scene_of({surface("floor", {{0, 0, 0}, {l, 0, 0}, {l, w, 0}, {0, w, 0}}),
                   surface("south_wall", {{0, 0, 0}, {0, 0, h}, {l, 0, h}, {l, 0, 0}}),
                   surface("north_wall", {{0, w, 0}, {l, w, 0}, {l, w, h}, {0, w, h}})},
                  patch_size_m);
}

}  // namespace urbanray::viewfactor::testing

namespace urbanray::viewfactor::testing {

GroupEstimate group_factor(const ViewFactors& vf, const mesh::ElementTable& elements,
                           const std::vector<std::uint32_t>& from,
                           const std::vector<std::uint32_t>& to) {
  double area = 0.0;
  for (const std::uint32_t i : from) area += elements.elements[i].area_m2;
  GroupEstimate g;
  double variance = 0.0;
  for (const std::uint32_t i : from) {
    const double w = elements.elements[i].area_m2 / area;
    double row = 0.0;
    double row_se = 0.0;
    for (const std::uint32_t j : to) {
      row += vf.factors.factor_between(i, j);
      row_se += vf.factors.stderr_between(i, j);
    }
    g.mean += w * row;
    variance += (w * row_se) * (w * row_se);
  }
  g.stderr_ = std::sqrt(variance);
  return g;
}

GroupEstimate group_sky_view(const ViewFactors& vf, const mesh::ElementTable& elements,
                             const std::vector<std::uint32_t>& from) {
  double area = 0.0;
  for (const std::uint32_t i : from) area += elements.elements[i].area_m2;
  GroupEstimate g;
  double variance = 0.0;
  for (const std::uint32_t i : from) {
    const double w = elements.elements[i].area_m2 / area;
    g.mean += w * vf.sky.sky_view_factor[i];
    variance += std::pow(w * vf.sky.sky_view_stderr[i], 2);
  }
  g.stderr_ = std::sqrt(variance);
  return g;
}

std::vector<std::uint32_t> elements_of_surface(const mesh::Mesh& mesh,
                                               const mesh::ElementTable& elements,
                                               std::uint32_t surface_index, double x_min,
                                               double x_max) {
  std::vector<std::uint32_t> result;
  for (const mesh::Element& e : elements.elements) {
    const mesh::Patch& patch = mesh.patches[e.patch_id];
    const mesh::Face& face = mesh.faces[patch.face_id];
    if (face.surface_index != surface_index) continue;
    if (patch.centroid_m.x < x_min || patch.centroid_m.x > x_max) continue;
    result.push_back(e.id);
  }
  return result;
}

void expect_identical(const ViewFactors& a, const ViewFactors& b) {
  EXPECT_EQ(a.rays_traced, b.rays_traced);
  EXPECT_EQ(a.samples.points_per_element, b.samples.points_per_element);
  EXPECT_EQ(a.sky.sky_view_factor, b.sky.sky_view_factor);
  EXPECT_EQ(a.sky.sky_view_stderr, b.sky.sky_view_stderr);
  EXPECT_EQ(a.sky.beyond_domain_fraction, b.sky.beyond_domain_fraction);
  EXPECT_EQ(a.sky.beyond_domain_stderr, b.sky.beyond_domain_stderr);
  EXPECT_EQ(a.sky.patch_start, b.sky.patch_start);
  EXPECT_EQ(a.sky.patch_id, b.sky.patch_id);
  EXPECT_EQ(a.sky.patch_weight, b.sky.patch_weight);
  EXPECT_EQ(a.factors.row_start, b.factors.row_start);
  EXPECT_EQ(a.factors.to_element, b.factors.to_element);
  EXPECT_EQ(a.factors.factor, b.factors.factor);
  EXPECT_EQ(a.factors.factor_stderr, b.factors.factor_stderr);
}

}  // namespace urbanray::viewfactor::testing
