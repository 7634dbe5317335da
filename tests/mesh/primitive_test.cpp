// Primitives: quads and triangles (v2 == v3), triangle_count, primitive_patch, orientation,
// shared vertices, and surface-kind names.
#include <gtest/gtest.h>

#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_invariants.h"
#include "mesh/mesh_test_scenes.h"

namespace urbanray::mesh {
namespace {

using testing::box_building;
using testing::make_scene;

TEST(SurfaceKindNames, AsInTheOutputTables) {
  EXPECT_EQ(to_string(SurfaceKind::wall), "wall");
  EXPECT_EQ(to_string(SurfaceKind::roof), "roof");
  EXPECT_EQ(to_string(SurfaceKind::ground), "ground");
  EXPECT_EQ(to_string(SurfaceKind::free), "free");
}

TEST(Primitives, ATriangleInOneCellIsOneTrianglePrimitive) {
  const Mesh mesh =
      build_mesh(make_scene(10.0, {}, {testing::surface("t", {{0, 0, 1}, {2, 0, 1}, {0, 3, 1}})}));
  ASSERT_EQ(mesh.patches.size(), 1u);
  ASSERT_EQ(mesh.primitives.size(), 1u);
  EXPECT_EQ(mesh.primitives[0][2], mesh.primitives[0][3]);
  EXPECT_EQ(mesh.triangle_count(), 1u);
  EXPECT_EQ(mesh.vertices.size(), 3u);
  EXPECT_NEAR(mesh.patches[0].area_m2, 3.0, 1e-12);
  EXPECT_NEAR(mesh.patches[0].centroid_m.x, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(mesh.patches[0].centroid_m.y, 1.0, 1e-12);
  EXPECT_NEAR(mesh.patches[0].centroid_m.z, 1.0, 1e-12);
  testing::expect_mesh_invariants(mesh, 10.0);
}

TEST(Primitives, QuadsCountTwoTriangles) {
  const Mesh mesh = build_mesh(make_scene(1.0, {box_building(1, {0, 0}, 2, 3, 4)}));
  EXPECT_EQ(mesh.primitives.size(), mesh.patches.size());
  EXPECT_EQ(mesh.triangle_count(), 2 * mesh.primitives.size());
}

TEST(Primitives, FullCellsOfAFaceShareTheirGridVertices) {
  // One wall of 2 x 2 cells has 3 x 3 grid vertices; five faces of a 2 x 2 x 2 cube.
  const Mesh mesh = build_mesh(make_scene(1.0, {box_building(1, {0, 0}, 2, 2, 2)}));
  ASSERT_EQ(mesh.faces.size(), 5u);
  EXPECT_EQ(mesh.vertices.size(), 5u * 9u);
}

TEST(Primitives, PrimitivePatchMapsEveryPrimitiveToItsPatch) {
  auto scene =
      make_scene(1.5, {box_building(1, {0.2, 0.1}, 7, 5, 6, 25.0)},
                 {testing::surface("tilted", {{0, 0, 0}, {4, 0, 0}, {4, 3, 3}, {0, 3, 3}})},
                 testing::ground(-5, -5, 12, 12));
  const Mesh mesh = build_mesh(scene);
  ASSERT_EQ(mesh.primitive_patch.size(), mesh.primitives.size());
  for (const Patch& p : mesh.patches) {
    for (std::uint32_t k = 0; k < p.primitive_count; ++k) {
      EXPECT_EQ(mesh.primitive_patch[p.first_primitive + k], p.id);
    }
    EXPECT_EQ(&mesh.face_of_patch(p.id), &mesh.faces[p.face_id]);
  }
  // Rotated roof cells and the ground around the rotated box are partly cut: triangles occur.
  EXPECT_LT(mesh.triangle_count(), 2 * mesh.primitives.size());
  testing::expect_primitives_consistent(mesh);
  testing::expect_patches_fit_cells(mesh, 1.5);
}

TEST(Primitives, HitPointsMapBackToFaceCoordinatesInsideTheirCell) {
  // The middle of every primitive, taken to face (u, v), falls in its patch's cell.
  const Mesh mesh = build_mesh(
      make_scene(2.0, {box_building(1, {3, 3}, 9, 7, 5, 40.0)}, {}, testing::ground(0, 0, 20, 20)));
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    const Patch& patch = mesh.patches[mesh.primitive_patch[p]];
    const Face& face = mesh.faces[patch.face_id];
    const auto& q = mesh.primitives[p];
    const Vec3 middle = (to_double(mesh.vertices[q[0]]) + to_double(mesh.vertices[q[1]]) +
                         to_double(mesh.vertices[q[2]])) /
                        3.0;
    const Vec2 uv = face.frame.to_face(middle);
    EXPECT_GE(uv.x, patch.cell.min_m.x - 1e-5);
    EXPECT_LE(uv.x, patch.cell.max_m.x + 1e-5);
    EXPECT_GE(uv.y, patch.cell.min_m.y - 1e-5);
    EXPECT_LE(uv.y, patch.cell.max_m.y + 1e-5);
    EXPECT_NEAR(dot(middle - face.frame.origin, face.frame.normal), 0.0, 1e-5);
    // Away from the outline (a triangle of some size), the middle is inside the region.
    const Vec3 e1 = to_double(mesh.vertices[q[1]]) - to_double(mesh.vertices[q[0]]);
    const Vec3 e2 = to_double(mesh.vertices[q[2]]) - to_double(mesh.vertices[q[0]]);
    if (0.5 * length(cross(e1, e2)) > 1e-2) {
      EXPECT_TRUE(testing::inside_outline(face.outline, uv)) << "primitive " << p;
    }
  }
}

}  // namespace
}  // namespace urbanray::mesh
