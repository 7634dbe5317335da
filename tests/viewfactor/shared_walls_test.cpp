// Shared walls: two touching boxes. The part of the tall box's east wall that the low box
// covers, and the low box's whole west wall, are cut out (exposed areas known exactly), and
// no wall patch left has a sky view factor of exactly 0 - which every patch of a covered wall
// would have.
#include <gtest/gtest.h>

#include "mesh/face_builder.h"
#include "mesh/mesh.h"
#include "mesh/shared_walls.h"
#include "view_factor_scenes.h"
#include "viewfactor/view_factors.h"

namespace urbanray::viewfactor {
namespace {

scene::Building box(int id, double x0, double y0, double x1, double y1, double height_m) {
  scene::Building building;
  building.id = id;
  building.footprint_m = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  building.height_m = height_m;
  return building;
}

// A: 10 x 10 x 10 m; B: x 10..20, y 2..8, 6 m tall, against A's east wall.
scene::Scene touching_boxes() {
  scene::Scene scene = testing::scene_of({}, 1.0);
  scene.buildings = {box(1, 0, 0, 10, 10, 10), box(2, 10, 2, 20, 8, 6)};
  scene::Ground ground;
  ground.x0_m = -20;
  ground.y0_m = -20;
  ground.x1_m = 40;
  ground.y1_m = 30;
  scene.ground = ground;
  return scene;
}

double wall_area_m2(const mesh::Mesh& mesh, int building_id) {
  double area = 0.0;
  for (const mesh::Face& face : mesh.faces) {
    if (face.kind == mesh::SurfaceKind::wall && face.building_id == building_id)
      area += face.area_m2;
  }
  return area;
}

TEST(SharedWalls, TouchingBoxesKeepOnlyTheirExposedWalls) {
  const mesh::Mesh mesh = mesh::build_mesh(touching_boxes());
  // The overlap is B's west wall, 6 m wide and 6 m tall, on both buildings.
  EXPECT_EQ(mesh.shared_walls.face_pairs, 1u);
  EXPECT_EQ(mesh.shared_walls.faces_cut, 1u);     // A's east wall keeps 100 - 36 m2
  EXPECT_EQ(mesh.shared_walls.faces_hidden, 1u);  // B's west wall is gone
  EXPECT_NEAR(mesh.shared_walls.hidden_area_m2, 72.0, 1e-9);
  EXPECT_NEAR(wall_area_m2(mesh, 1), 4 * 100.0 - 36.0, 1e-9);
  EXPECT_NEAR(wall_area_m2(mesh, 2), 2 * 60.0 + 36.0, 1e-9);
  // The patches carry the faces' areas (the cut follows patch boundaries here, but the sum
  // holds for any cut).
  double patch_area = 0.0;
  for (const mesh::Patch& patch : mesh.patches) {
    const mesh::Face& face = mesh.faces[patch.face_id];
    if (face.kind == mesh::SurfaceKind::wall) patch_area += patch.area_m2;
  }
  EXPECT_NEAR(patch_area, 364.0 + 156.0, 1e-6);
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) EXPECT_EQ(mesh.faces[i].id, i);
}

TEST(SharedWalls, NoWallPatchLeftIsHiddenFromTheSky) {
  const testing::Prepared prepared = testing::prepare(touching_boxes());
  const ViewFactors vf =
      compute_view_factors(*prepared.mesh, prepared.elements, *prepared.tracer, {}, 7);
  std::size_t walls = 0;
  for (std::uint32_t e = 0; e < prepared.elements.elements.size(); ++e) {
    const mesh::Face& face = prepared.mesh->face_of_patch(prepared.elements.elements[e].patch_id);
    if (face.kind != mesh::SurfaceKind::wall) continue;
    ++walls;
    EXPECT_GT(vf.sky.sky_view_factor[e], 0.0) << "element " << e << " on face " << face.id;
  }
  EXPECT_EQ(walls, 364u + 156u);  // 1 m patches on whole-metre walls
}

TEST(SharedWalls, WithoutTheCutTheCoveredWallIsAllThere) {
  // The same faces before the cut: B's west wall is a face of 36 m2 (what the cut removes).
  const std::vector<mesh::Face> faces = mesh::build_faces(touching_boxes());
  double west_of_b = 0.0;
  for (const mesh::Face& face : faces) {
    if (face.building_id == 2 && face.kind == mesh::SurfaceKind::wall && face.frame.normal.x < -0.5)
      west_of_b += face.area_m2;
  }
  EXPECT_DOUBLE_EQ(west_of_b, 36.0);
}

}  // namespace
}  // namespace urbanray::viewfactor
