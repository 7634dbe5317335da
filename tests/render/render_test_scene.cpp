#include "render_test_scene.h"

#include "materials/face_layout.h"
#include "materials/material_catalog.h"
#include "rt/ray_tracer_factory.h"

namespace urbanray::render::testing {

const materials::BuildingType& test_building_type() {
  static const materials::BuildingType type = [] {
    const auto& catalog = materials::MaterialCatalog::builtin();
    materials::BuildingType t;
    t.name = "RenderTestType";
    t.wall = {2.0, 1.5, 2.0, 3.0, 0.8, 0.2};
    t.base_material = catalog.default_wall();
    t.window_material = *catalog.find("glass");
    t.roof_material = catalog.default_roof();
    t.base_texture = materials::Image(2, 2, kBaseTexelA);
    t.base_texture.set(1, 0, kBaseTexelB);
    t.base_texture.set(0, 1, kBaseTexelB);
    t.window_texture = materials::Image(1, 1, kWindowTexel);
    t.base_tile_m = {1.0, 1.0};
    return t;
  }();
  return type;
}

std::unique_ptr<BoxScene> make_box_scene() {
  const auto& catalog = materials::MaterialCatalog::builtin();
  auto owner = std::make_unique<BoxScene>();
  BoxScene& box = *owner;
  box.scene.name = "render-test";
  box.scene.settings.patch_size_m = 2.0;
  scene::Building building;
  building.id = 1;
  building.footprint_m = {
      {0.0, 0.0}, {kBoxLength_m, 0.0}, {kBoxLength_m, kBoxWidth_m}, {0.0, kBoxWidth_m}};
  building.height_m = kBoxHeight_m;
  building.wall_material = catalog.default_wall();
  building.roof_material = catalog.default_roof();
  box.scene.buildings.push_back(building);
  scene::Ground ground;
  ground.material = catalog.default_ground();
  ground.x0_m = -30.0;
  ground.y0_m = -30.0;
  ground.x1_m = 40.0;
  ground.y1_m = 40.0;
  box.scene.ground = ground;
  box.mesh = mesh::build_mesh(box.scene);
  for (mesh::Face& face : box.mesh.faces) {
    if (face.kind == mesh::SurfaceKind::wall) {
      face.layout = materials::FaceLayout::windowed(test_building_type(), face.extent_m);
    }
  }
  box.tracer = rt::make_ray_tracer(rt::default_backend(), box.mesh);
  box.merged_tracer =
      rt::make_ray_tracer(rt::default_backend(), box.mesh, rt::PrimitiveSet::merged);
  return owner;
}

}  // namespace urbanray::render::testing
