#include "output/element_series.h"

#include <cmath>

#include "core/check.h"
#include "core/input_error.h"
#include "core/number_format.h"
#include "core/number_parsing.h"
#include "core/text_file.h"
#include "simulation/field_descriptor.h"

namespace urbanray::output {
namespace {

constexpr std::string_view kFixedHeader = "time,element,patch,surface_kind";
constexpr std::size_t kFixedColumns = 4;

constexpr mesh::SurfaceKind kSurfaceKinds[] = {mesh::SurfaceKind::wall, mesh::SurfaceKind::roof,
                                               mesh::SurfaceKind::ground, mesh::SurfaceKind::free};

struct CsvField {
  std::string_view text;
  int column = 0;  // 1-based character column
};

// The fields of a line split at every comma: the series never quotes a field.
std::vector<CsvField> split_at_commas(std::string_view line) {
  std::vector<CsvField> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    fields.push_back({line.substr(start, end - start), static_cast<int>(start) + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::string quoted(std::string_view text) { return "\"" + std::string(text) + "\""; }

}  // namespace

ElementSeriesWriter::ElementSeriesWriter(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                         std::vector<ElementSeriesColumn> columns)
    : columns_(std::move(columns)) {
  header_ = kFixedHeader;
  std::vector<std::string> labels;
  for (const ElementSeriesColumn& column : columns_) {
    std::string label = simulation::column_name(column.name, column.unit);
    UR_CHECK(label != "time" && label != "element" && label != "patch" && label != "surface_kind",
             "a field is not labelled like a fixed column");
    for (const std::string& other : labels)
      UR_CHECK_NE(other, label, "fields have distinct labels");
    header_ += ',';
    header_ += label;
    labels.push_back(std::move(label));
  }
  header_ += '\n';
  text_ = header_;

  element_prefix_.reserve(elements.elements.size());
  for (const mesh::Element& element : elements.elements) {
    UR_CHECK_LT(element.patch_id, mesh.patches.size(), "an element's patch is the mesh's");
    std::string prefix = ",";
    prefix += std::to_string(element.id);
    prefix += ',';
    prefix += std::to_string(element.patch_id);
    prefix += ',';
    prefix += mesh::to_string(mesh.patches[element.patch_id].kind);
    element_prefix_.push_back(std::move(prefix));
  }
}

void ElementSeriesWriter::append_step(std::string_view time_iso,
                                      std::span<const ElementFieldView> fields) {
  UR_CHECK_EQ(time_iso.find_first_of(",\"\r\n"), std::string_view::npos,
              "a step's time needs no CSV quoting");
  UR_CHECK_EQ(fields.size(), columns_.size(), "a step gives every column of the series");
  for (std::size_t f = 0; f < fields.size(); ++f) {
    UR_CHECK(fields[f].name == columns_[f].name && fields[f].unit == columns_[f].unit,
             "a step gives the series' columns in their order");
    UR_CHECK_EQ(fields[f].values.size(), element_prefix_.size(), "a field has a value per element");
  }
  text_.reserve(text_.size() +
                element_prefix_.size() * (time_iso.size() + 24 + fields.size() * 20));
  for (std::size_t e = 0; e < element_prefix_.size(); ++e) {
    text_ += time_iso;
    text_ += element_prefix_[e];
    for (const ElementFieldView& field : fields) {
      const double value = field.values[e];
      // An empty or "nan" field would read back as no number: a non-finite value is a bug
      // upstream, not something to write.
      UR_CHECK(std::isfinite(value), "output field values are finite");
      text_ += ',';
      text_ += format_number(value);
    }
    text_ += '\n';
  }
  ++step_count_;
}

std::string ElementSeriesWriter::take_text() {
  std::string taken = std::move(text_);
  text_.clear();
  return taken;
}

std::optional<std::size_t> ElementSeriesTable::find_column(std::string_view label) const {
  for (std::size_t i = 0; i < value_columns.size(); ++i) {
    if (value_columns[i] == label) return i;
  }
  return std::nullopt;
}

ElementSeriesTable read_element_series(const std::filesystem::path& path) {
  return parse_element_series(read_text_file(path, "element series file"), path.string());
}

ElementSeriesTable parse_element_series(std::string_view text, const std::string& path) {
  ElementSeriesTable table;
  std::size_t field_count = 0;
  int line_number = 0;
  std::size_t line_start = 0;
  while (line_start < text.size()) {
    std::size_t line_end = text.find('\n', line_start);
    if (line_end == std::string_view::npos) line_end = text.size();
    std::string_view line = text.substr(line_start, line_end - line_start);
    line_start = line_end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const auto at = [&](int column) { return FileLocation{path, line_number, column}; };
    const std::vector<CsvField> fields = split_at_commas(line);

    // Step 1: the header names the fixed columns, then the value columns.
    if (line_number == 1) {
      if (line.substr(0, kFixedHeader.size()) != kFixedHeader ||
          (line.size() > kFixedHeader.size() && line[kFixedHeader.size()] != ',')) {
        throw InputError(at(1), "element series header: expected it to start with " +
                                    std::string(kFixedHeader) + ", got " + quoted(line));
      }
      for (std::size_t i = kFixedColumns; i < fields.size(); ++i) {
        if (fields[i].text.empty()) {
          throw InputError(at(fields[i].column), "element series header: empty column name");
        }
        table.value_columns.emplace_back(fields[i].text);
      }
      field_count = fields.size();
      table.values.resize(table.value_columns.size());
      continue;
    }

    // Step 2: a row: time, ids, surface kind, numbers.
    if (fields.size() != field_count) {
      throw InputError(at(1), "element series row: expected " + std::to_string(field_count) +
                                  " fields (as in the header), got " +
                                  std::to_string(fields.size()));
    }
    if (fields[0].text.empty()) throw InputError(at(1), "time: expected a time, got nothing");
    table.time.emplace_back(fields[0].text);
    for (std::size_t i : {std::size_t{1}, std::size_t{2}}) {
      const auto id = parse_uint64(fields[i].text);
      if (!id || *id > UINT32_MAX) {
        throw InputError(at(fields[i].column), std::string(i == 1 ? "element" : "patch") +
                                                   ": expected a non-negative integer id, got " +
                                                   quoted(fields[i].text));
      }
      (i == 1 ? table.element : table.patch).push_back(static_cast<std::uint32_t>(*id));
    }
    std::optional<mesh::SurfaceKind> kind;
    for (const mesh::SurfaceKind candidate : kSurfaceKinds) {
      if (fields[3].text == mesh::to_string(candidate)) kind = candidate;
    }
    if (!kind) {
      throw InputError(at(fields[3].column), "surface_kind: unknown " + quoted(fields[3].text) +
                                                 "; known: wall, roof, ground, free");
    }
    table.surface_kind.push_back(*kind);
    for (std::size_t i = kFixedColumns; i < fields.size(); ++i) {
      const auto value = parse_finite_double(fields[i].text);
      if (!value) {
        const std::string& label = table.value_columns[i - kFixedColumns];
        throw InputError(at(fields[i].column),
                         label + ": expected a finite number, got " + quoted(fields[i].text));
      }
      table.values[i - kFixedColumns].push_back(*value);
    }
  }
  if (line_number == 0) {
    throw InputError(FileLocation{path, 1, 1}, "element series: empty file; expected the header " +
                                                   std::string(kFixedHeader) + ",...");
  }
  return table;
}

}  // namespace urbanray::output
