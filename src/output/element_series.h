// The per-element time series of a run (DIR/elements.csv, docs/outputs.md): one row per
// element and step, steps in time order and elements in ElementTable order within a step:
//   time,element,patch,surface_kind,<field columns>
// time is the step's local time in ISO 8601 as the caller gives it; element and patch are ids
// (ElementTable, Mesh::patches); surface_kind is wall, roof, ground or free; then one column
// per field, in the order the writer was given, labelled simulation::column_name(name, unit)
// ("surface_temperature_K"). Numbers are the shortest text that reads back to the same
// double, locale-independent. No field is ever quoted or empty, so any CSV reader, or a split
// at commas, reads the file; read_element_series() reads it back into columns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/element.h"
#include "mesh/face.h"
#include "mesh/mesh.h"
#include "output/element_field_view.h"

namespace urbanray::output {

// A field column of the series: the name and unit its ElementFieldView carries each step.
struct ElementSeriesColumn {
  std::string name;  // "surface_temperature"
  std::string unit;  // "K"
};

class ElementSeriesWriter {
 public:
  // The text starts with the header line. Field labels must be distinct.
  ElementSeriesWriter(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                      std::vector<ElementSeriesColumn> columns);

  // One row per element for the step at time_iso (no comma, quote or line break in it).
  // `fields` are the columns given at construction, in that order (same name and unit), each
  // with one finite value per element.
  void append_step(std::string_view time_iso, std::span<const ElementFieldView> fields);

  // Everything accumulated so far (the header and every row appended).
  const std::string& text() const { return text_; }
  // Moves out what has accumulated since the last take_text() (the header comes with the
  // first) and starts empty, so a long run can stream its rows to a file step by step.
  std::string take_text();

  std::size_t step_count() const { return step_count_; }
  const std::string& header() const { return header_; }

 private:
  std::vector<ElementSeriesColumn> columns_;
  std::vector<std::string> element_prefix_;  // per element: ",element,patch,surface_kind"
  std::string header_;
  std::string text_;
  std::size_t step_count_ = 0;
};

// An elements.csv read back, column by column (one entry per row in each).
struct ElementSeriesTable {
  std::vector<std::string> value_columns;  // the header's labels after surface_kind
  std::vector<std::string> time;
  std::vector<std::uint32_t> element;
  std::vector<std::uint32_t> patch;
  std::vector<mesh::SurfaceKind> surface_kind;
  std::vector<std::vector<double>> values;  // values[value column][row]

  std::size_t row_count() const { return time.size(); }
  // The index into value_columns/values of the column labelled `label`, if there is one.
  std::optional<std::size_t> find_column(std::string_view label) const;
};

// Reads a file in the format above; an InputError at file:line:column names what is wrong
// (header, field count, an id, a surface kind, a number).
ElementSeriesTable read_element_series(const std::filesystem::path& path);
// The same from text; `path` only names the source in errors.
ElementSeriesTable parse_element_series(std::string_view text, const std::string& path);

}  // namespace urbanray::output
