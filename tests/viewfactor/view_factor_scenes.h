// Scenes of free surfaces for the view-factor tests, filled as Scene structs directly.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/vec.h"
#include "mesh/element.h"
#include "mesh/mesh.h"
#include "rt/ray_tracer.h"
#include "scene/scene.h"
#include "viewfactor/view_factors.h"

namespace urbanray::viewfactor::testing {

// A free surface with the default material; front side where the vertices run CCW.
scene::Surface surface(std::string name, std::vector<Vec3> polygon_m);
scene::Scene scene_of(std::vector<scene::Surface> surfaces, double patch_size_m = 1.0);

// A mesh with its elements and the default backend over it (the mesh outlives the tracer).
struct Prepared {
  std::unique_ptr<mesh::Mesh> mesh;
  mesh::ElementTable elements;
  std::unique_ptr<rt::RayTracer> tracer;
};
Prepared prepare(const scene::Scene& scene);

// Howell C-11: unit squares one unit apart, z = 0 facing up and z = 1 facing down.
scene::Scene opposed_unit_squares(double patch_size_m = 1.0);
// Howell C-14: a unit square on z = 0 facing up and one on y = 0 facing +y, sharing the edge
// from (0, 0, 0) to (1, 0, 0).
scene::Scene perpendicular_unit_squares(double patch_size_m = 1.0);
// A street canyon along x of the given length: floor y in [0, W] at z = 0, walls at y = 0 and
// y = W of height H, all facing into the canyon.
scene::Scene street_canyon(double width_m, double height_m, double length_m,
                           double patch_size_m = 1.0);

// Every output of two view-factor computations is equal, bit for bit (GoogleTest expectations).
void expect_identical(const ViewFactors& a, const ViewFactors& b);

}  // namespace urbanray::viewfactor::testing

namespace urbanray::viewfactor::testing {

// An area-weighted factor between groups of elements (e.g. all patches of one surface):
// F_AB = sum_{i in A} (A_i / A_A) sum_{j in B} F_ij. Its standard error treats rows as
// independent (they come from different points) and the entries of one row as fully
// correlated (the same rays), sum_j SE_ij: an upper bound.
struct GroupEstimate {
  double mean = 0.0;
  double stderr_ = 0.0;
};
GroupEstimate group_factor(const ViewFactors& vf, const mesh::ElementTable& elements,
                           const std::vector<std::uint32_t>& from,
                           const std::vector<std::uint32_t>& to);
GroupEstimate group_sky_view(const ViewFactors& vf, const mesh::ElementTable& elements,
                             const std::vector<std::uint32_t>& from);
// Elements whose patch lies on free surface `surface_index` (and whose centroid x is within
// [x_min, x_max]).
std::vector<std::uint32_t> elements_of_surface(const mesh::Mesh& mesh,
                                               const mesh::ElementTable& elements,
                                               std::uint32_t surface_index, double x_min = -1e30,
                                               double x_max = 1e30);

// Every output of two view-factor computations is equal, bit for bit (GoogleTest expectations).
void expect_identical(const ViewFactors& a, const ViewFactors& b);

}  // namespace urbanray::viewfactor::testing
