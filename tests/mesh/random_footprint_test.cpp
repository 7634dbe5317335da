// Property tests with fixed seeds: random star-shaped footprints at random patch sizes keep
// area closure and analytic areas; random grounds full of overlapping footprints are covered
// by their patches exactly where the even-odd rule says the region is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_invariants.h"
#include "mesh/mesh_test_scenes.h"
#include "mesh/patch_grid.h"
#include "mesh/polygon.h"

namespace urbanray::mesh {
namespace {

std::vector<Vec2> random_footprint(std::mt19937_64& rng, Vec2 center, double radius_m) {
  const std::size_t vertices = 3 + rng() % 14;
  auto ring = testing::random_star_polygon(rng(), vertices, center, radius_m);
  if (signed_area(ring) < 0.0) std::reverse(ring.begin(), ring.end());
  return ring;
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  return length(p - (a + d * t));
}

double distance_to_outline(const FaceOutline& outline, Vec2 p) {
  double best = INFINITY;
  for (const auto* rings : {&outline.included, &outline.excluded}) {
    for (const auto& ring : *rings) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        best = std::min(best, distance_to_segment(p, ring[i], ring[(i + 1) % ring.size()]));
      }
    }
  }
  return best;
}

bool inside_convex(const std::vector<Vec2>& polygon, Vec2 p) {
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec2 a = polygon[k];
    const Vec2 b = polygon[(k + 1) % polygon.size()];
    if (cross(b - a, p - a) < 0.0) return false;
  }
  return true;
}

// Random points of a face: covered by one of the primitives of the patch of their cell
// exactly when the outline says they are in the region (points near the outline skipped).
void expect_coverage_matches_outline(const Mesh& mesh, const Face& face, double patch_size_m,
                                     std::mt19937_64& rng, int samples) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, const Patch*> patch_of_cell;
  for (const Patch& p : mesh.patches) {
    if (p.face_id == face.id) patch_of_cell[{p.cell.column, p.cell.row}] = &p;
  }
  const PatchGrid grid = make_patch_grid(face.extent_m, patch_size_m);
  std::uniform_real_distribution<double> u(0.0, face.extent_m.x);
  std::uniform_real_distribution<double> v(0.0, face.extent_m.y);
  int checked = 0;
  for (int s = 0; s < samples; ++s) {
    const Vec2 p{u(rng), v(rng)};
    if (distance_to_outline(face.outline, p) < 1e-4) continue;
    const auto column = static_cast<std::uint32_t>(
        std::upper_bound(grid.u_bounds_m.begin(), grid.u_bounds_m.end(), p.x) -
        grid.u_bounds_m.begin() - 1);
    const auto row = static_cast<std::uint32_t>(
        std::upper_bound(grid.v_bounds_m.begin(), grid.v_bounds_m.end(), p.y) -
        grid.v_bounds_m.begin() - 1);
    // Skip points on cell lines too: they belong to two cells.
    if (std::abs(p.x - grid.u_bounds_m[column]) < 1e-4 ||
        std::abs(p.x - grid.u_bounds_m[column + 1]) < 1e-4 ||
        std::abs(p.y - grid.v_bounds_m[row]) < 1e-4 ||
        std::abs(p.y - grid.v_bounds_m[row + 1]) < 1e-4) {
      continue;
    }
    bool covered = false;
    const auto it = patch_of_cell.find({column, row});
    if (it != patch_of_cell.end()) {
      for (std::uint32_t k = 0; k < it->second->primitive_count && !covered; ++k) {
        const auto polygon =
            testing::primitive_in_face(mesh, it->second->first_primitive + k, face);
        covered = inside_convex(polygon, p);
      }
    }
    EXPECT_EQ(covered, testing::inside_outline(face.outline, p))
        << "face " << face.id << " at (" << p.x << ", " << p.y << ")";
    ++checked;
  }
  EXPECT_GT(checked, samples / 2);
}

TEST(RandomFootprints, ClosureAndAnalyticAreasAtRandomPatchSizes) {
  std::mt19937_64 rng(1234567);
  std::uniform_real_distribution<double> patch_size(0.25, 6.0);
  std::uniform_real_distribution<double> height(1.0, 40.0);
  std::uniform_real_distribution<double> radius(2.0, 30.0);
  std::uniform_real_distribution<double> angle(0.0, 360.0);
  std::uniform_real_distribution<double> offset(-1000.0, 1000.0);
  for (int trial = 0; trial < 150; ++trial) {
    SCOPED_TRACE(trial);
    const double size = patch_size(rng);
    auto building = testing::footprint_building(
        trial, random_footprint(rng, {offset(rng), offset(rng)}, radius(rng)), height(rng));
    building.roof_u_axis_deg = trial % 3 == 0 ? 0.0 : angle(rng);
    const Mesh mesh = build_mesh(testing::make_scene(size, {building}));
    const auto& fp = building.footprint_m;
    ASSERT_EQ(mesh.faces.size(), fp.size() + 1);
    for (std::size_t i = 0; i < fp.size(); ++i) {
      const double expected = length(fp[(i + 1) % fp.size()] - fp[i]) * building.height_m;
      EXPECT_NEAR(mesh.faces[i].area_m2, expected, 1e-9 * expected);
    }
    const double roof = signed_area(fp);
    EXPECT_NEAR(mesh.faces.back().area_m2, roof, 1e-9 * roof);
    testing::expect_mesh_invariants(mesh, size);
    if (trial % 10 == 0) expect_coverage_matches_outline(mesh, mesh.faces.back(), size, rng, 400);
  }
}

TEST(RandomFootprints, GroundFullOfOverlappingFootprints) {
  std::mt19937_64 rng(424242);
  std::uniform_real_distribution<double> position(-10.0, 110.0);
  std::uniform_real_distribution<double> radius(3.0, 15.0);
  for (int trial = 0; trial < 12; ++trial) {
    SCOPED_TRACE(trial);
    const double size = 0.5 + 0.75 * trial;
    std::vector<scene::Building> buildings;
    for (int b = 0; b < 25; ++b) {
      buildings.push_back(testing::footprint_building(
          b, random_footprint(rng, {position(rng), position(rng)}, radius(rng)), 5.0));
    }
    const Mesh mesh =
        build_mesh(testing::make_scene(size, buildings, {}, testing::ground(0, 0, 100, 100)));
    const Face& ground = mesh.faces.back();
    EXPECT_GT(ground.area_m2, 0.0);
    EXPECT_LT(ground.area_m2, 10000.0);
    testing::expect_mesh_invariants(mesh, size);
    expect_coverage_matches_outline(mesh, ground, size, rng, 2000);
  }
}

TEST(RandomFootprints, FreePolygonsInRandomPlanes) {
  std::mt19937_64 rng(777);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  std::uniform_real_distribution<double> patch_size(0.3, 4.0);
  for (int trial = 0; trial < 60; ++trial) {
    SCOPED_TRACE(trial);
    // A random orthonormal basis (e1, e2) of the plane; trial 0 is horizontal.
    Vec3 n =
        trial == 0 ? Vec3{0, 0, 1} : normalize(Vec3{gaussian(rng), gaussian(rng), gaussian(rng)});
    const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 e1 = normalize(cross(helper, n));
    const Vec3 e2 = cross(n, e1);
    const Vec3 origin{gaussian(rng) * 50.0, gaussian(rng) * 50.0, gaussian(rng) * 20.0};
    const auto ring = random_footprint(rng, {0, 0}, 10.0);
    std::vector<Vec3> polygon;
    for (const Vec2& p : ring) polygon.push_back(origin + e1 * p.x + e2 * p.y);
    const double size = patch_size(rng);
    const Mesh mesh = build_mesh(testing::make_scene(size, {}, {testing::surface("s", polygon)}));
    ASSERT_EQ(mesh.faces.size(), 1u);
    const double area = signed_area(ring);
    EXPECT_NEAR(mesh.faces[0].area_m2, area, 1e-9 * area);
    EXPECT_GT(dot(mesh.faces[0].frame.normal, n), 1.0 - 1e-12);
    testing::expect_mesh_invariants(mesh, size);
    if (trial % 6 == 0) expect_coverage_matches_outline(mesh, mesh.faces[0], size, rng, 400);
  }
}

}  // namespace
}  // namespace urbanray::mesh
