// Material detail's element tables (mesh::detailed_elements): patches of windowed walls split
// into one element per material of the layout, with area fractions sampled from it; every
// other patch stays one element; element_at answers by the layout.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "materials/building_type_registry.h"
#include "materials/face_layout.h"
#include "materials/material_catalog.h"
#include "mesh/element.h"
#include "mesh/mesh.h"
#include "mesh_test_scenes.h"

namespace urbanray::mesh {
namespace {

// A 12 m x 12 m x 4.4 m CheckBoard block (Table 3.1: windows 1.5 m x 1.5 m, gap 1.5 m, floor
// 2.2 m, window fraction 1, edge gap 0; its window map is all glass) on a ground, 1 m patches.
// Per 12 m wall: n = floor(12 / 3) = 4 windows a floor, the row 4 x 1.5 + 3 x 1.5 = 10.5 m
// centred (from u = 0.75), floors = 2, each window centred in its floor: v in [0.35, 1.85)
// and [2.55, 4.05). Glass: 8 windows x 2.25 m^2 = 18 m^2 of the wall's 52.8 m^2.
struct CheckBoardBlock {
  const materials::BuildingTypeRegistry& types = materials::BuildingTypeRegistry::standard();
  scene::Scene scene;
  Mesh mesh;
  materials::MaterialId glass, wall;
  CheckBoardBlock() {
    scene::Building block = testing::box_building(1, {0.0, 0.0}, 12.0, 12.0, 4.4);
    const auto type = types.find("CheckBoard");
    EXPECT_TRUE(type.has_value());
    block.building_type = *type;
    block.wall_material = types.type(*type).base_material;
    block.roof_material = types.type(*type).roof_material;
    scene = testing::make_scene(1.0, {block}, {}, testing::ground(-5, -5, 17, 17));
    scene.building_types = &types;
    mesh = build_mesh(scene);
    glass = types.type(*type).window_material;
    wall = types.type(*type).base_material;
  }
};

TEST(DetailedElements, WallPatchesSplitByTheWindowsAndNothingElseDoes) {
  const CheckBoardBlock block;
  const ElementTable table = detailed_elements(block.mesh);
  ASSERT_EQ(table.first_element_of_patch.size(), block.mesh.patches.size() + 1);
  std::map<std::uint32_t, double> glass_area_of_face;
  for (const Patch& patch : block.mesh.patches) {
    const std::uint32_t first = table.first_element_of_patch[patch.id];
    const std::uint32_t count = table.element_count_of_patch(patch.id);
    ASSERT_GE(count, 1u);
    double fraction_sum = 0.0;
    for (std::uint32_t e = first; e < first + count; ++e) {
      const Element& element = table.elements[e];
      EXPECT_EQ(element.id, e);
      EXPECT_EQ(element.patch_id, patch.id);
      if (e > first) {
        EXPECT_LT(table.elements[e - 1].material.index, element.material.index);
      }
      EXPECT_DOUBLE_EQ(element.area_m2, element.area_fraction * patch.area_m2);
      fraction_sum += element.area_fraction;
      // Its inside point is of its own material.
      EXPECT_EQ(block.mesh.faces[patch.face_id].layout.at(element.inside_uv_m).material,
                element.material);
      if (element.material == block.glass) glass_area_of_face[patch.face_id] += element.area_m2;
    }
    EXPECT_NEAR(fraction_sum, 1.0, 1e-12);
    if (patch.kind != SurfaceKind::wall) {
      EXPECT_EQ(count, 1u) << "roofs and the ground are uniform";
      EXPECT_EQ(table.elements[first].material, patch.material);
    }
  }
  // 18 m^2 of glass per wall, to the 32 x 32 sampling: window sides at u = 0.75 + 1.5 k fall
  // between sample centres exactly, the tops and bottoms (v = 0.35, 1.85, 2.55, 4.05) do not:
  // each of those 4 edges x 6 m of window shifts by at most 1/32 of a 1 m patch row.
  ASSERT_EQ(glass_area_of_face.size(), 4u);
  for (const auto& [face, area] : glass_area_of_face) {
    EXPECT_NEAR(area, 18.0, 4.0 * 6.0 / 32.0) << "face " << face;
  }
}

TEST(DetailedElements, ElementAtFollowsTheLayout) {
  const CheckBoardBlock block;
  const ElementTable table = detailed_elements(block.mesh);
  for (const Patch& patch : block.mesh.patches) {
    if (patch.kind != SurfaceKind::wall || table.element_count_of_patch(patch.id) < 2) continue;
    const materials::FaceLayout& layout = block.mesh.faces[patch.face_id].layout;
    for (int k = 0; k < 25; ++k) {
      const Vec2 uv{
          patch.cell.min_m.x + (0.1 + 0.2 * (k % 5)) * (patch.cell.max_m.x - patch.cell.min_m.x),
          patch.cell.min_m.y + (0.1 + 0.2 * (k / 5)) * (patch.cell.max_m.y - patch.cell.min_m.y)};
      const std::uint32_t e = table.element_at(patch.id, uv);
      EXPECT_EQ(table.elements[e].patch_id, patch.id);
      EXPECT_EQ(table.elements[e].material, layout.at(uv).material);
    }
  }
}

TEST(DetailedElements, WithoutBuildingTypesItIsOneElementPerPatch) {
  const scene::Scene scene =
      testing::make_scene(1.0, {testing::box_building(1, {0.0, 0.0}, 12.0, 12.0, 4.4)}, {},
                          testing::ground(-5, -5, 17, 17));
  const Mesh mesh = build_mesh(scene);
  const ElementTable detailed = detailed_elements(mesh);
  const ElementTable uniform = one_element_per_patch(mesh);
  ASSERT_EQ(detailed.elements.size(), uniform.elements.size());
  EXPECT_EQ(detailed.first_element_of_patch, uniform.first_element_of_patch);
  for (std::size_t e = 0; e < uniform.elements.size(); ++e) {
    EXPECT_EQ(detailed.elements[e].material, uniform.elements[e].material);
    EXPECT_EQ(detailed.elements[e].area_m2, uniform.elements[e].area_m2);
  }
}

}  // namespace
}  // namespace urbanray::mesh
