// A footprint with a courtyard: the courtyard's walls face into it, the roof has it as a hole,
// and the ground inside it is ground (areas known exactly).
#include <gtest/gtest.h>

#include "mesh/face_builder.h"
#include "mesh/mesh.h"
#include "mesh/mesh_test_scenes.h"

namespace urbanray::mesh {
namespace {

// 20 x 20 m, 5 m tall, around a 10 x 10 m yard (clockwise) in its middle.
scene::Scene courtyard_scene() {
  scene::Building building =
      testing::footprint_building(1, {{0, 0}, {20, 0}, {20, 20}, {0, 20}}, 5.0);
  building.footprint_holes_m = {{{5, 5}, {5, 15}, {15, 15}, {15, 5}}};
  return testing::make_scene(1.0, {building}, {}, testing::ground(-10, -10, 30, 30));
}

TEST(Courtyard, WallsRoofAndGroundHaveTheirExactAreas) {
  const Mesh mesh = build_mesh(courtyard_scene());
  double wall = 0, roof = 0, ground = 0;
  for (const Face& face : mesh.faces) {
    (face.kind == SurfaceKind::wall   ? wall
     : face.kind == SurfaceKind::roof ? roof
                                      : ground) += face.area_m2;
  }
  EXPECT_DOUBLE_EQ(wall, 4 * 20 * 5.0 + 4 * 10 * 5.0);
  EXPECT_DOUBLE_EQ(roof, 400.0 - 100.0);
  EXPECT_NEAR(ground, 40 * 40 - 300.0, 1e-9);  // the yard's 100 m2 is ground
  double patches = 0;
  for (const Patch& patch : mesh.patches) patches += patch.area_m2;
  EXPECT_NEAR(patches, 600.0 + 300.0 + 1300.0, 1e-6);
  EXPECT_EQ(mesh.shared_walls.face_pairs, 0u);
}

TEST(Courtyard, YardWallsFaceIntoTheYard) {
  const std::vector<Face> faces = build_faces(courtyard_scene());
  ASSERT_EQ(faces.size(), 4u + 4u + 1u + 1u);
  for (std::size_t i = 4; i < 8; ++i) {
    const Face& wall = faces[i];
    const Vec3 middle = wall.frame.to_world(wall.extent_m * 0.5);
    const Vec3 to_yard_centre = Vec3{10, 10, middle.z} - middle;
    EXPECT_GT(dot(wall.frame.normal, to_yard_centre), 0.0) << "yard wall " << i - 4;
  }
}

}  // namespace
}  // namespace urbanray::mesh
