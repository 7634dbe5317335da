#include "output/output_test_meshes.h"

#include "materials/material_catalog.h"

namespace urbanray::output::testing {

mesh::Mesh two_patch_mesh() {
  const auto& catalog = materials::MaterialCatalog::builtin();
  mesh::Mesh mesh;
  mesh.vertices = {{0.0f, 0.0f, 0.0f},
                   {1.0f, 0.0f, 0.0f},
                   {1.0f, 0.0f, 1.0f},
                   {0.0f, 0.0f, 1.0f},
                   {1.5f, 0.25f, 0.1f}};
  mesh.primitives = {{0, 1, 2, 3}, {1, 4, 2, 2}};
  mesh.primitive_patch = {0, 1};

  mesh::Patch wall;
  wall.id = 0;
  wall.face_id = 0;
  wall.kind = mesh::SurfaceKind::wall;
  wall.material = catalog.default_wall();
  wall.area_m2 = 4.0;
  wall.first_primitive = 0;
  wall.primitive_count = 1;
  mesh::Patch roof = wall;
  roof.id = 1;
  roof.face_id = 1;
  roof.kind = mesh::SurfaceKind::roof;
  roof.material = catalog.default_roof();
  roof.area_m2 = 0.5;
  roof.first_primitive = 1;
  mesh.patches = {wall, roof};
  return mesh;
}

mesh::ElementTable two_patch_elements() {
  const auto& catalog = materials::MaterialCatalog::builtin();
  mesh::ElementTable table;
  table.elements = {
      {0, 0, catalog.default_wall(), 0.25, 1.0, {}},
      {1, 0, *catalog.find("concrete"), 0.75, 3.0, {}},
      {2, 1, catalog.default_roof(), 1.0, 0.5, {}},
  };
  table.first_element_of_patch = {0, 2, 3};
  return table;
}

}  // namespace urbanray::output::testing
