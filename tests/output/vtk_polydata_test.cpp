#include "output/vtk_polydata.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "mesh/mesh_test_scenes.h"
#include "output/output_test_meshes.h"
#include "output/vtk_test_reading.h"

namespace urbanray::output {
namespace {

using testing::array_values;
using testing::named_array;

pugi::xml_node cell_data(const pugi::xml_document& document) {
  return document.child("VTKFile").child("PolyData").child("Piece").child("CellData");
}

pugi::xml_document parse(const std::string& xml) {
  pugi::xml_document document;
  const pugi::xml_parse_result result = document.load_string(xml.c_str());
  EXPECT_TRUE(result) << result.description() << " at offset " << result.offset;
  return document;
}

TEST(VtkPolyData, HandMadeMeshEveryNumber) {
  const mesh::Mesh mesh = testing::two_patch_mesh();
  const mesh::ElementTable elements = testing::two_patch_elements();
  // Patch 0 is elements 0 (1 m2) and 1 (3 m2): its cell shows 1/4 * 10 + 3/4 * 30 = 25.
  const std::vector<double> shortwave = {10.0, 30.0, 7.0};
  const std::vector<double> temperature = {290.0, 290.0, 301.125};
  const std::vector<ElementFieldView> fields = {{"absorbed_shortwave", "W/m2", shortwave},
                                                {"surface_temperature", "K", temperature}};
  const pugi::xml_document document = parse(vtk_polydata_xml(mesh, elements, fields));

  const pugi::xml_node file = document.child("VTKFile");
  EXPECT_STREQ(file.attribute("type").value(), "PolyData");
  EXPECT_STREQ(file.attribute("version").value(), "1.0");
  EXPECT_STREQ(file.attribute("byte_order").value(), "LittleEndian");
  const pugi::xml_node piece = file.child("PolyData").child("Piece");
  EXPECT_EQ(piece.attribute("NumberOfPoints").as_int(), 5);
  EXPECT_EQ(piece.attribute("NumberOfPolys").as_int(), 2);

  // Points: the vertices, once each, as the floats they are.
  const pugi::xml_node points = piece.child("Points").child("DataArray");
  EXPECT_STREQ(points.attribute("type").value(), "Float32");
  EXPECT_EQ(points.attribute("NumberOfComponents").as_int(), 3);
  const std::vector<float> xyz = array_values<float>(points);
  ASSERT_EQ(xyz.size(), 15u);
  for (std::size_t v = 0; v < 5; ++v) {
    EXPECT_EQ(xyz[3 * v], mesh.vertices[v].x);
    EXPECT_EQ(xyz[3 * v + 1], mesh.vertices[v].y);
    EXPECT_EQ(xyz[3 * v + 2], mesh.vertices[v].z);
  }

  // Polys: the quad with 4 vertices, the triangle (stored v2 == v3) with 3.
  const pugi::xml_node polys = piece.child("Polys");
  EXPECT_EQ(array_values<int>(named_array(polys, "connectivity")),
            (std::vector<int>{0, 1, 2, 3, 1, 4, 2}));
  EXPECT_EQ(array_values<int>(named_array(polys, "offsets")), (std::vector<int>{4, 7}));

  // Cell data: the fields per patch, then patch_id and surface_kind.
  const pugi::xml_node cells = piece.child("CellData");
  EXPECT_STREQ(cells.attribute("Scalars").value(), "absorbed_shortwave_W_m2");
  const pugi::xml_node shortwave_array = named_array(cells, "absorbed_shortwave_W_m2");
  EXPECT_STREQ(shortwave_array.attribute("type").value(), "Float64");
  EXPECT_EQ(array_values<double>(shortwave_array), (std::vector<double>{25.0, 7.0}));
  EXPECT_EQ(array_values<double>(named_array(cells, "surface_temperature_K")),
            (std::vector<double>{290.0, 301.125}));
  const pugi::xml_node patch_ids = named_array(cells, "patch_id");
  EXPECT_STREQ(patch_ids.attribute("type").value(), "Int32");
  EXPECT_EQ(array_values<int>(patch_ids), (std::vector<int>{0, 1}));
  const pugi::xml_node kinds = named_array(cells, "surface_kind");
  EXPECT_STREQ(kinds.attribute("type").value(), "Int32");
  EXPECT_EQ(array_values<int>(kinds),
            (std::vector<int>{static_cast<int>(mesh::SurfaceKind::wall),
                              static_cast<int>(mesh::SurfaceKind::roof)}));
  EXPECT_EQ(std::distance(cells.children("DataArray").begin(), cells.children("DataArray").end()),
            4);
}

TEST(VtkPolyData, WriterRepeatsTheGeometryAndChangesOnlyTheFields) {
  const mesh::Mesh mesh = testing::two_patch_mesh();
  const mesh::ElementTable elements = testing::two_patch_elements();
  const VtkPolyDataWriter writer(mesh, elements);
  const std::vector<double> step1 = {1.0, 1.0, 2.0};
  const std::vector<double> step2 = {-0.5, 0.1, 1e-300};
  const std::vector<ElementFieldView> fields1 = {{"sunlit_fraction", "", step1}};
  const std::vector<ElementFieldView> fields2 = {{"sunlit_fraction", "", step2}};
  const std::string xml1 = writer.xml(fields1);
  EXPECT_EQ(xml1, vtk_polydata_xml(mesh, elements, fields1));
  const pugi::xml_document document = parse(writer.xml(fields2));
  const pugi::xml_node cells = cell_data(document);
  // Patch 0: 1/4 * -0.5 + 3/4 * 0.1 = -0.05, in floating point as the writer computes it.
  EXPECT_EQ(array_values<double>(named_array(cells, "sunlit_fraction")),
            (std::vector<double>{0.25 * -0.5 + 0.75 * 0.1, 1e-300}));
}

TEST(VtkPolyData, NoFieldsStillHasThePatchArrays) {
  const pugi::xml_document document =
      parse(vtk_polydata_xml(testing::two_patch_mesh(), testing::two_patch_elements(), {}));
  const pugi::xml_node cells = cell_data(document);
  EXPECT_TRUE(cells.attribute("Scalars").empty());
  EXPECT_EQ(array_values<int>(named_array(cells, "patch_id")), (std::vector<int>{0, 1}));
}

TEST(VtkPolyData, TwoBuildingSceneCountsOffsetsAndValues) {
  // A box and a rotated box on a ground: the ground around the rotated footprint has
  // triangles, so both polygon sizes occur.
  const scene::Scene scene =
      mesh::testing::make_scene(2.0,
                                {mesh::testing::box_building(1, {0.0, 0.0}, 10.0, 6.0, 9.0),
                                 mesh::testing::box_building(2, {18.0, 2.0}, 8.0, 5.0, 12.0, 30.0)},
                                {}, mesh::testing::ground(-10.0, -10.0, 40.0, 30.0));
  const mesh::Mesh mesh = mesh::build_mesh(scene);
  const mesh::ElementTable elements = mesh::one_element_per_patch(mesh);
  const auto triangles = static_cast<std::size_t>(std::count_if(
      mesh.primitives.begin(), mesh.primitives.end(), [](const auto& q) { return q[2] == q[3]; }));
  ASSERT_GT(triangles, 0u);
  ASSERT_LT(triangles, mesh.primitives.size());

  std::vector<double> value(elements.elements.size());
  for (const mesh::Element& element : elements.elements) {
    value[element.id] = 280.0 + 0.25 * element.patch_id;
  }
  const std::vector<ElementFieldView> fields = {{"surface_temperature", "K", value}};
  const pugi::xml_document document = parse(vtk_polydata_xml(mesh, elements, fields));
  const pugi::xml_node piece = document.child("VTKFile").child("PolyData").child("Piece");
  EXPECT_EQ(piece.attribute("NumberOfPoints").as_ullong(), mesh.vertices.size());
  EXPECT_EQ(piece.attribute("NumberOfPolys").as_ullong(), mesh.primitives.size());
  EXPECT_EQ(array_values<float>(piece.child("Points").child("DataArray")).size(),
            3 * mesh.vertices.size());

  const pugi::xml_node polys = piece.child("Polys");
  const std::vector<int> connectivity = array_values<int>(named_array(polys, "connectivity"));
  const std::vector<int> offsets = array_values<int>(named_array(polys, "offsets"));
  ASSERT_EQ(offsets.size(), mesh.primitives.size());
  EXPECT_EQ(connectivity.size(), 4 * mesh.primitives.size() - triangles);
  int previous = 0;
  for (std::size_t cell = 0; cell < offsets.size(); ++cell) {
    const auto& primitive = mesh.primitives[cell];
    const int corners = primitive[2] == primitive[3] ? 3 : 4;
    ASSERT_EQ(offsets[cell] - previous, corners) << "cell " << cell;
    for (int k = 0; k < corners; ++k) {
      EXPECT_EQ(connectivity[static_cast<std::size_t>(previous + k)],
                static_cast<int>(primitive[static_cast<std::size_t>(k)]));
    }
    previous = offsets[cell];
  }
  EXPECT_EQ(static_cast<std::size_t>(previous), connectivity.size());

  const pugi::xml_node cells = piece.child("CellData");
  const std::vector<double> temperatures =
      array_values<double>(named_array(cells, "surface_temperature_K"));
  const std::vector<int> patch_ids = array_values<int>(named_array(cells, "patch_id"));
  const std::vector<int> kinds = array_values<int>(named_array(cells, "surface_kind"));
  ASSERT_EQ(temperatures.size(), mesh.primitives.size());
  ASSERT_EQ(patch_ids.size(), mesh.primitives.size());
  ASSERT_EQ(kinds.size(), mesh.primitives.size());
  for (std::size_t cell = 0; cell < mesh.primitives.size(); ++cell) {
    const std::uint32_t patch = mesh.primitive_patch[cell];
    EXPECT_EQ(patch_ids[cell], static_cast<int>(patch));
    EXPECT_EQ(kinds[cell], static_cast<int>(mesh.patches[patch].kind));
    EXPECT_EQ(temperatures[cell], 280.0 + 0.25 * patch);
  }
}

TEST(VtkPvd, CollectionOfSteps) {
  const std::vector<PvdEntry> entries = {{0.0, vtk_step_file_name(0)},
                                         {3600.0, vtk_step_file_name(1)},
                                         {5400.5, "steps/a&b \"c\".vtp"}};
  const pugi::xml_document document = parse(vtk_pvd_xml(entries));
  const pugi::xml_node file = document.child("VTKFile");
  EXPECT_STREQ(file.attribute("type").value(), "Collection");
  EXPECT_STREQ(file.attribute("version").value(), "1.0");
  EXPECT_STREQ(file.attribute("byte_order").value(), "LittleEndian");
  std::vector<pugi::xml_node> data_sets;
  for (const pugi::xml_node node : file.child("Collection").children("DataSet")) {
    data_sets.push_back(node);
  }
  ASSERT_EQ(data_sets.size(), 3u);
  const char* expected_times[] = {"0", "3600", "5400.5"};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_STREQ(data_sets[i].attribute("timestep").value(), expected_times[i]);
    EXPECT_STREQ(data_sets[i].attribute("group").value(), "");
    EXPECT_STREQ(data_sets[i].attribute("part").value(), "0");
    EXPECT_EQ(data_sets[i].attribute("file").value(), entries[i].file);
  }
}

TEST(VtkPvd, EmptyCollection) {
  const pugi::xml_document document = parse(vtk_pvd_xml({}));
  const pugi::xml_node collection = document.child("VTKFile").child("Collection");
  ASSERT_TRUE(collection);
  EXPECT_FALSE(collection.first_child());
}

TEST(VtkPvd, StepFileNames) {
  EXPECT_EQ(vtk_step_file_name(0), "steps/step_0001.vtp");
  EXPECT_EQ(vtk_step_file_name(41), "steps/step_0042.vtp");
  EXPECT_EQ(vtk_step_file_name(9998), "steps/step_9999.vtp");
  EXPECT_EQ(vtk_step_file_name(9999), "steps/step_10000.vtp");
}

TEST(VtkPolyDataDeathTest, FieldOfTheWrongLengthIsABug) {
  const std::vector<double> too_short = {1.0, 2.0};
  const std::vector<ElementFieldView> fields = {{"sunlit_fraction", "", too_short}};
  EXPECT_DEATH(vtk_polydata_xml(testing::two_patch_mesh(), testing::two_patch_elements(), fields),
               "a field has a value per element");
}

}  // namespace
}  // namespace urbanray::output
