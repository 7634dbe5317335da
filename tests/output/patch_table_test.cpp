#include "output/patch_table.h"

#include <gtest/gtest.h>

namespace urbanray::output {
namespace {

TEST(PatchTable, HeaderAndOneRowPerPatch) {
  const auto& catalog = materials::MaterialCatalog::builtin();
  mesh::Mesh mesh;
  mesh::Patch wall;
  wall.id = 0;
  wall.face_id = 3;
  wall.kind = mesh::SurfaceKind::wall;
  wall.building_id = 7;
  wall.material = *catalog.find("red_brick");
  wall.centroid_m = {0.5, -0.25, 2.0};
  wall.normal = {0.0, -1.0, 0.0};
  wall.area_m2 = 1.0;
  mesh::Patch ground = wall;
  ground.id = 1;
  ground.face_id = 4;
  ground.kind = mesh::SurfaceKind::ground;
  ground.building_id.reset();
  ground.material = *catalog.find("asphalt");
  ground.normal = {0.0, 0.0, 1.0};
  ground.area_m2 = 0.75;
  mesh.patches = {wall, ground};

  EXPECT_EQ(patch_table_csv(mesh),
            "patch_id,building_id,surface,face_id,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,material\n"
            "0,7,wall,3,0.5,-0.25,2,0,-1,0,1,red_brick\n"
            "1,,ground,4,0.5,-0.25,2,0,0,1,0.75,asphalt\n");
}

}  // namespace
}  // namespace urbanray::output
