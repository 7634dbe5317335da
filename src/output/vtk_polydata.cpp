#include "output/vtk_polydata.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <pugixml.hpp>

#include "core/check.h"
#include "core/number_format.h"
#include "output/patch_mean.h"
#include "simulation/field_descriptor.h"

namespace urbanray::output {
namespace {

// Values per line in the ASCII arrays: short lines keep the file readable in an editor.
constexpr std::size_t kValuesPerLine = 8;
constexpr std::string_view kArrayIndent = "          ";

void append_float(std::string& out, float value) {
  if (value == 0.0f) {  // also -0
    out += '0';
    return;
  }
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  UR_CHECK_EQ(result.ec, std::errc(), "a float fits 32 characters");
  out.append(buffer.data(), result.ptr);
}

void append_integer(std::string& out, std::int64_t value) {
  std::array<char, 24> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  UR_CHECK_EQ(result.ec, std::errc(), "an integer fits 24 characters");
  out.append(buffer.data(), result.ptr);
}

// <DataArray type=... Name=... format="ascii"> with the values `count` of them, each written by
// append_value(out, i), values_per_line on a line.
template <typename AppendValue>
void append_data_array(std::string& out, std::string_view type, std::string_view name,
                       std::size_t components, std::size_t count, std::size_t values_per_line,
                       AppendValue append_value) {
  out += "        <DataArray type=\"";
  out += type;
  out += '"';
  if (!name.empty()) {
    out += " Name=\"";
    out += name;
    out += '"';
  }
  if (components != 1) {
    out += " NumberOfComponents=\"";
    append_integer(out, static_cast<std::int64_t>(components));
    out += '"';
  }
  out += " format=\"ascii\">\n";
  for (std::size_t i = 0; i < count; ++i) {
    const bool line_start = i % values_per_line == 0;
    if (line_start) {
      out += kArrayIndent;
    } else {
      out += ' ';
    }
    append_value(out, i);
    if (i + 1 == count || (i + 1) % values_per_line == 0) out += '\n';
  }
  out += "        </DataArray>\n";
}

bool is_triangle(const std::array<std::uint32_t, 4>& primitive) {
  return primitive[2] == primitive[3];
}

}  // namespace

VtkPolyDataWriter::VtkPolyDataWriter(const mesh::Mesh& mesh, const mesh::ElementTable& elements)
    : elements_(elements), cell_count_(mesh.primitives.size()), cell_patch_(mesh.primitive_patch) {
  UR_CHECK_EQ(mesh.primitive_patch.size(), mesh.primitives.size(), "a patch for every primitive");
  UR_CHECK_EQ(elements.first_element_of_patch.size(), mesh.patches.size() + 1,
              "the element table is the mesh's");
  // Int32 connectivity and offsets (VTK's default id type before 9.0; readable everywhere).
  UR_CHECK(mesh.primitives.size() * 4 <
               static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()),
           "the polygons' vertex count fits Int32");
  UR_CHECK(
      mesh.vertices.size() < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()),
      "the vertex count fits Int32");

  // Step 1: the document's head, up to the piece.
  head_ =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <PolyData>\n"
      "    <Piece NumberOfPoints=\"";
  append_integer(head_, static_cast<std::int64_t>(mesh.vertices.size()));
  head_ += "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"";
  append_integer(head_, static_cast<std::int64_t>(cell_count_));
  head_ += "\">\n";

  // Step 2: the cell arrays that do not change from step to step.
  append_data_array(
      patch_arrays_, "Int32", kVtkPatchIdArray, 1, cell_count_, kValuesPerLine,
      [&](std::string& out, std::size_t cell) { append_integer(out, mesh.primitive_patch[cell]); });
  append_data_array(patch_arrays_, "Int32", kVtkSurfaceKindArray, 1, cell_count_, kValuesPerLine,
                    [&](std::string& out, std::size_t cell) {
                      const auto kind = mesh.patches[mesh.primitive_patch[cell]].kind;
                      append_integer(out, static_cast<std::int64_t>(kind));
                    });

  // Step 3: the geometry: shared points, then one polygon per primitive (3 or 4 vertices).
  tail_ = "      <Points>\n";
  append_data_array(tail_, "Float32", "Points", 3, mesh.vertices.size() * 3, 3,
                    [&](std::string& out, std::size_t i) {
                      const Vec3f& v = mesh.vertices[i / 3];
                      append_float(out, i % 3 == 0 ? v.x : (i % 3 == 1 ? v.y : v.z));
                    });
  tail_ += "      </Points>\n      <Polys>\n";
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;
  connectivity.reserve(mesh.primitives.size() * 4);
  offsets.reserve(mesh.primitives.size());
  for (const auto& primitive : mesh.primitives) {
    const std::size_t corners = is_triangle(primitive) ? 3 : 4;
    for (std::size_t k = 0; k < corners; ++k) {
      UR_CHECK_LT(primitive[k], mesh.vertices.size(), "primitive vertices index the mesh's");
      connectivity.push_back(primitive[k]);
    }
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  append_data_array(tail_, "Int32", "connectivity", 1, connectivity.size(), kValuesPerLine,
                    [&](std::string& out, std::size_t i) { append_integer(out, connectivity[i]); });
  append_data_array(tail_, "Int32", "offsets", 1, offsets.size(), kValuesPerLine,
                    [&](std::string& out, std::size_t i) { append_integer(out, offsets[i]); });
  tail_ +=
      "      </Polys>\n"
      "    </Piece>\n"
      "  </PolyData>\n"
      "</VTKFile>\n";
}

std::string VtkPolyDataWriter::xml(std::span<const ElementFieldView> fields) const {
  std::vector<std::string> labels;
  labels.reserve(fields.size());
  for (const ElementFieldView& field : fields) {
    UR_CHECK_EQ(field.values.size(), elements_.elements.size(), "a field has a value per element");
    std::string label = simulation::column_name(field.name, field.unit);
    UR_CHECK(label != kVtkPatchIdArray && label != kVtkSurfaceKindArray,
             "a field is not labelled like a patch array");
    for (const std::string& other : labels) {
      UR_CHECK_NE(other, label, "fields have distinct labels");
    }
    labels.push_back(std::move(label));
  }

  std::string out;
  // Field values are up to ~24 characters each.
  out.reserve(head_.size() + patch_arrays_.size() + tail_.size() +
              fields.size() * cell_count_ * 25 + 256);
  out += head_;
  out += "      <CellData";
  if (!labels.empty()) {
    out += " Scalars=\"";
    out += labels.front();
    out += '"';
  }
  out += ">\n";
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const std::vector<double> patch_values = area_weighted_patch_means(elements_, fields[f].values);
    append_data_array(out, "Float64", labels[f], 1, cell_count_, kValuesPerLine,
                      [&](std::string& text, std::size_t cell) {
                        const double value = patch_values[cell_patch_[cell]];
                        // VTK's ASCII reader cannot read "nan" or "inf" back.
                        UR_CHECK(std::isfinite(value), "output field values are finite");
                        text += format_number(value);
                      });
  }
  out += patch_arrays_;
  out += "      </CellData>\n";
  out += tail_;
  return out;
}

std::string vtk_polydata_xml(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                             std::span<const ElementFieldView> fields) {
  return VtkPolyDataWriter(mesh, elements).xml(fields);
}

std::string vtk_pvd_xml(std::span<const PvdEntry> entries) {
  // pugixml writes the attributes, so a file name with '&' or '"' is escaped correctly.
  pugi::xml_document document;
  pugi::xml_node declaration = document.append_child(pugi::node_declaration);
  declaration.append_attribute("version") = "1.0";
  pugi::xml_node root = document.append_child("VTKFile");
  root.append_attribute("type") = "Collection";
  root.append_attribute("version") = "1.0";
  root.append_attribute("byte_order") = "LittleEndian";
  pugi::xml_node collection = root.append_child("Collection");
  for (const PvdEntry& entry : entries) {
    UR_CHECK(std::isfinite(entry.time_s), "a step's time is finite");
    pugi::xml_node data_set = collection.append_child("DataSet");
    data_set.append_attribute("timestep") = format_number(entry.time_s).c_str();
    data_set.append_attribute("group") = "";
    data_set.append_attribute("part") = "0";
    data_set.append_attribute("file") = entry.file.c_str();
  }
  std::ostringstream text;
  document.save(text, "  ", pugi::format_indent, pugi::encoding_utf8);
  return text.str();
}

std::string vtk_step_file_name(std::size_t step_index) {
  std::array<char, 48> buffer{};
  const int length =
      std::snprintf(buffer.data(), buffer.size(), "steps/step_%04zu.vtp", step_index + 1);
  UR_CHECK(length > 0 && static_cast<std::size_t>(length) < buffer.size(),
           "a step file name fits its buffer");
  return std::string(buffer.data(), static_cast<std::size_t>(length));
}

}  // namespace urbanray::output
