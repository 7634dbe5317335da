// Patches: counts, cells, order, full cells as one quad, analytic partial cells, and the
// mesh invariants over scenes of every kind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <tbb/global_control.h>

#include "mesh/mesh.h"
#include "mesh/mesh_invariants.h"
#include "mesh/mesh_test_scenes.h"

namespace urbanray::mesh {
namespace {

using testing::box_building;
using testing::footprint_building;
using testing::make_scene;

std::size_t patches_of_face(const Mesh& mesh, std::uint32_t face_id) {
  std::size_t n = 0;
  for (const Patch& p : mesh.patches) n += p.face_id == face_id ? 1 : 0;
  return n;
}

TEST(Patches, BoxAtAMultipleOfThePatchSizeIsAllFullCells) {
  const Mesh mesh = build_mesh(make_scene(5.0, {box_building(3, {0, 0}, 20, 10, 30)}));
  // Walls 4 x 6, 2 x 6, 4 x 6, 2 x 6 cells; roof 4 x 2.
  ASSERT_EQ(mesh.patches.size(), 24u + 12u + 24u + 12u + 8u);
  EXPECT_EQ(patches_of_face(mesh, 0), 24u);
  EXPECT_EQ(patches_of_face(mesh, 1), 12u);
  EXPECT_EQ(patches_of_face(mesh, 4), 8u);
  EXPECT_EQ(mesh.primitives.size(), mesh.patches.size());
  for (const Patch& p : mesh.patches) {
    EXPECT_EQ(p.primitive_count, 1u);
    EXPECT_DOUBLE_EQ(p.area_m2, 25.0);
    EXPECT_EQ(p.building_id, 3);
  }
  testing::expect_mesh_invariants(mesh, 5.0);
}

TEST(Patches, NonMultipleSizesGiveEqualSmallerCells) {
  const Mesh mesh = build_mesh(make_scene(2.5, {box_building(1, {0, 0}, 7.3, 4.1, 9.7)}));
  // 7.3 m: 3 columns of 2.433 m; 4.1 m: 2 of 2.05 m; 9.7 m: 4 rows of 2.425 m.
  ASSERT_EQ(mesh.patches.size(), 12u + 8u + 12u + 8u + 6u);
  const Patch& first = mesh.patches[0];
  EXPECT_NEAR(first.cell.max_m.x - first.cell.min_m.x, 7.3 / 3.0, 1e-12);
  EXPECT_NEAR(first.cell.max_m.y - first.cell.min_m.y, 9.7 / 4.0, 1e-12);
  EXPECT_EQ(mesh.primitives.size(), mesh.patches.size());
  testing::expect_mesh_invariants(mesh, 2.5);
}

TEST(Patches, RowMajorOrderWithinAFaceAndFaceOrderAcrossFaces) {
  const Mesh mesh = build_mesh(make_scene(1.0, {box_building(1, {0, 0}, 3, 2, 2)}));
  // Wall 0: 3 columns x 2 rows.
  ASSERT_GE(mesh.patches.size(), 6u);
  const std::uint32_t expected[6][2] = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(mesh.patches[i].face_id, 0u);
    EXPECT_EQ(mesh.patches[i].cell.column, expected[i][0]);
    EXPECT_EQ(mesh.patches[i].cell.row, expected[i][1]);
  }
  EXPECT_EQ(mesh.patches[6].face_id, 1u);
}

TEST(Patches, FaceOrderIsBuildingsThenSurfacesThenGround) {
  auto scene =
      make_scene(5.0, {box_building(1, {0, 0}, 10, 10, 10), box_building(2, {20, 0}, 5, 5, 5)},
                 {testing::surface("plate", {{0, 0, 30}, {1, 0, 30}, {1, 1, 30}})},
                 testing::ground(-10, -10, 40, 20));
  const Mesh mesh = build_mesh(scene);
  const SurfaceKind kinds[] = {SurfaceKind::wall, SurfaceKind::wall, SurfaceKind::wall,
                               SurfaceKind::wall, SurfaceKind::roof, SurfaceKind::wall,
                               SurfaceKind::wall, SurfaceKind::wall, SurfaceKind::wall,
                               SurfaceKind::roof, SurfaceKind::free, SurfaceKind::ground};
  ASSERT_EQ(mesh.faces.size(), std::size(kinds));
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    EXPECT_EQ(mesh.faces[i].id, i);
    EXPECT_EQ(mesh.faces[i].kind, kinds[i]) << "face " << i;
  }
  EXPECT_EQ(mesh.faces[4].building_id, 1);
  EXPECT_EQ(mesh.faces[9].building_id, 2);
  EXPECT_FALSE(mesh.faces[10].building_id.has_value());
  EXPECT_FALSE(mesh.faces[11].building_id.has_value());
  EXPECT_EQ(mesh.faces[10].material, scene.surfaces[0].material);
  EXPECT_EQ(mesh.faces[11].material, scene.ground->material);
  EXPECT_EQ(mesh.faces[0].material, scene.buildings[0].wall_material);
  EXPECT_EQ(mesh.faces[4].material, scene.buildings[0].roof_material);
  testing::expect_mesh_invariants(mesh, 5.0);
}

TEST(Patches, PartialGroundCellHasTheAnalyticAreaAndCentroid) {
  // Ground 10 x 10 in 5 m cells; a 2 x 2 building at (2, 2) takes a corner out of cell (0, 0).
  const Mesh mesh = build_mesh(
      make_scene(5.0, {box_building(1, {2, 2}, 2, 2, 4)}, {}, testing::ground(0, 0, 10, 10)));
  const Face& g = mesh.faces.back();
  std::vector<const Patch*> ground;
  for (const Patch& p : mesh.patches) {
    if (p.face_id == g.id) ground.push_back(&p);
  }
  ASSERT_EQ(ground.size(), 4u);
  const Patch& cut = *ground[0];
  EXPECT_EQ(cut.cell.column, 0u);
  EXPECT_EQ(cut.cell.row, 0u);
  EXPECT_NEAR(cut.area_m2, 21.0, 1e-12);
  const double c = (25.0 * 2.5 - 4.0 * 3.0) / 21.0;
  EXPECT_NEAR(cut.centroid_m.x, c, 1e-12);
  EXPECT_NEAR(cut.centroid_m.y, c, 1e-12);
  EXPECT_EQ(cut.centroid_m.z, 0.0);
  EXPECT_GT(cut.primitive_count, 1u);
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(ground[i]->primitive_count, 1u);
    EXPECT_DOUBLE_EQ(ground[i]->area_m2, 25.0);
  }
  EXPECT_NEAR(ground[3]->centroid_m.x, 7.5, 1e-12);
  EXPECT_NEAR(ground[3]->centroid_m.y, 7.5, 1e-12);
  testing::expect_mesh_invariants(mesh, 5.0);
}

TEST(Patches, CellsWhollyUnderABuildingAreNoPatches) {
  const Mesh mesh = build_mesh(
      make_scene(1.0, {box_building(1, {2, 2}, 4, 4, 3)}, {}, testing::ground(0, 0, 8, 8)));
  std::size_t ground = 0;
  for (const Patch& p : mesh.patches) ground += p.kind == SurfaceKind::ground ? 1 : 0;
  EXPECT_EQ(ground, 64u - 16u);
  testing::expect_mesh_invariants(mesh, 1.0);
}

TEST(Patches, ElevatedBuildingCutsNoGroundAndStartsAtItsBase) {
  const Mesh mesh = build_mesh(make_scene(1.0, {box_building(1, {2, 2}, 4, 4, 3, 0.0, 5.0)}, {},
                                          testing::ground(0, 0, 8, 8)));
  EXPECT_DOUBLE_EQ(mesh.faces.back().area_m2, 64.0);
  EXPECT_DOUBLE_EQ(mesh.faces[0].frame.origin.z, 5.0);
  EXPECT_DOUBLE_EQ(mesh.faces[4].frame.origin.z, 8.0);
  testing::expect_mesh_invariants(mesh, 1.0);
}

TEST(Patches, InvariantsHoldForConcaveRotatedAndFreeFacesAtSeveralSizes) {
  for (const double size : {0.7, 1.0, 2.5, 4.0}) {
    SCOPED_TRACE(size);
    auto scene = make_scene(
        size,
        {box_building(1, {0, 0}, 14, 9, 11, 30.0),
         footprint_building(2, {{20, 0}, {30, 0}, {30, 4}, {24, 4}, {24, 10}, {20, 10}}, 7),
         footprint_building(
             3, {{40, 0}, {52, 0}, {52, 10}, {48, 10}, {48, 3}, {44, 3}, {44, 10}, {40, 10}}, 5),
         box_building(4, {-12, 15}, 8, 5, 20, 110.0)},
        {testing::surface("triangle", {{0, 0, 1}, {2, 0, 1}, {0, 3, 1}}),
         testing::surface("tilted", {{0, 0, 0}, {4, 0, 0}, {4, 3, 3}, {0, 3, 3}}),
         testing::surface("vertical", {{1, 1, 0}, {4, 5, 0}, {4, 5, 2}, {1, 1, 2}})},
        testing::ground(-20, -15, 60, 30));
    testing::expect_mesh_invariants(build_mesh(scene), size);
  }
}

bool same_mesh(const Mesh& a, const Mesh& b) {
  if (a.vertices.size() != b.vertices.size() || a.patches.size() != b.patches.size()) return false;
  for (std::size_t i = 0; i < a.patches.size(); ++i) {
    if (a.patches[i].area_m2 != b.patches[i].area_m2 ||
        a.patches[i].centroid_m != b.patches[i].centroid_m ||
        a.patches[i].first_primitive != b.patches[i].first_primitive) {
      return false;
    }
  }
  return std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vec3f)) ==
             0 &&
         a.primitives == b.primitives && a.primitive_patch == b.primitive_patch;
}

TEST(Patches, MeshingIsDeterministic) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> position(0.0, 200.0);
  std::uniform_real_distribution<double> size(5.0, 40.0);
  std::uniform_real_distribution<double> angle(0.0, 90.0);
  std::vector<scene::Building> buildings;
  for (int i = 0; i < 60; ++i) {
    buildings.push_back(box_building(i, {position(rng), position(rng)}, size(rng), size(rng),
                                     size(rng), i % 2 ? angle(rng) : 0.0));
  }
  const auto scene = make_scene(2.0, buildings, {}, testing::ground(-10, -10, 250, 250));
  const Mesh a = build_mesh(scene);
  const Mesh b = build_mesh(scene);
  EXPECT_TRUE(same_mesh(a, b));
  {
    // One thread and several give the same mesh.
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    EXPECT_TRUE(same_mesh(a, build_mesh(scene)));
  }
  {
    tbb::global_control four_threads(tbb::global_control::max_allowed_parallelism, 4);
    EXPECT_TRUE(same_mesh(a, build_mesh(scene)));
  }
  testing::expect_mesh_invariants(a, 2.0);
}

}  // namespace
}  // namespace urbanray::mesh
