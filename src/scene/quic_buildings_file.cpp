#include "scene/quic_buildings_file.h"

#include <limits>
#include <optional>

#include "core/input_error.h"
#include "core/text_file.h"
#include "scene/footprint.h"
#include "scene/number_parsing.h"

namespace urbanray::scene {
namespace {

constexpr std::string_view kBlanks = " \t\r\n";

bool starts_with(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

struct Line {
  std::string_view text;  // without the line end
  int number = 0;         // 1-based
};

// Walks the file's lines. Blank lines and comment lines ("!..." other than the "!Start ..."
// and "!End ..." markers that frame buildings and polygons) carry no values and are skipped.
class QuicLineReader {
 public:
  QuicLineReader(std::string path, std::string_view text) : path_(std::move(path)) {
    if (starts_with(text, "\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte-order mark
    int number = 1;
    while (!text.empty() || number == 1) {
      const std::size_t end = text.find('\n');
      std::string_view line = text.substr(0, end);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // Windows line ends
      lines_.push_back({line, number++});
      if (end == std::string_view::npos) break;
      text.remove_prefix(end + 1);
    }
  }

  FileLocation at(const Line& line, std::size_t column_index = 0) const {
    return FileLocation{path_, line.number, static_cast<int>(column_index) + 1};
  }
  FileLocation line_at(const Line& line) const { return FileLocation{path_, line.number, 0}; }

  [[noreturn]] void fail(const FileLocation& where, const std::string& message) const {
    throw InputError(where, message);
  }

  const Line& first_line() {
    next_ = 1;
    return lines_.front();
  }

  // The next line holding a value or a marker; fails with "expected <what>" at the end.
  const Line& next_meaningful(const std::string& what) {
    while (next_ < lines_.size()) {
      const Line& line = lines_[next_++];
      const std::string_view content = trim_blanks(line.text);
      if (content.empty()) continue;
      if (content.front() == '!' && !is_marker(content)) continue;
      return line;
    }
    const Line& last = lines_.back();
    fail(line_at(last), "expected " + what + ", got the end of the file");
  }

  // Whether anything but blanks and comments is left.
  std::optional<Line> peek_meaningful() {
    const std::size_t saved = next_;
    while (next_ < lines_.size()) {
      const Line& line = lines_[next_++];
      const std::string_view content = trim_blanks(line.text);
      if (content.empty() || (content.front() == '!' && !is_marker(content))) continue;
      next_ = saved;
      return line;
    }
    next_ = saved;
    return std::nullopt;
  }

  // A value line: the text before any '!' must be exactly one number.
  struct Token {
    std::string_view text;
    FileLocation where;
    Line line;
  };
  Token value_token(const std::string& what) {
    const Line& line = next_meaningful(what);
    const std::string_view values = line.text.substr(0, line.text.find('!'));
    const std::vector<Word> words = split_at_blanks(values);
    if (words.empty()) {
      fail(at(line),
           "expected " + what + " (a number), got '" + std::string(trim_blanks(line.text)) + "'");
    }
    if (words.size() > 1) {
      fail(at(line, words[0].offset),
           "expected one number for " + what + ", got '" + std::string(trim_blanks(values)) + "'");
    }
    return Token{words[0].text, at(line, words[0].offset), line};
  }

  struct LocatedNumber {
    double value;
    FileLocation where;
  };
  LocatedNumber number(const std::string& what) {
    const Token token = value_token(what);
    const auto value = parse_finite_double(token.text);
    if (!value) fail(token.where, what + ": " + number_error(token.text));
    return {*value, token.where};
  }

  struct LocatedInteger {
    long long value;
    FileLocation where;
  };
  LocatedInteger integer(const std::string& what) {
    const Token token = value_token(what);
    const auto value = parse_int64(token.text);
    if (!value) {
      fail(token.where, what + ": expected an integer, got '" + std::string(token.text) + "'");
    }
    return {static_cast<long long>(*value), token.where};
  }

  // Two numbers "x y" on one line (a polygon node).
  Vec2 node(const std::string& what) {
    const Line& line = next_meaningful(what);
    const std::string_view values = line.text.substr(0, line.text.find('!'));
    const std::vector<Word> words = split_at_blanks(values);
    if (words.size() != 2) {
      fail(at(line, words.size() > 2 ? words[2].offset : 0),
           "expected " + what + " as two numbers \"x y\", got '" +
               std::string(trim_blanks(line.text)) + "'");
    }
    double xy[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      const auto value = parse_finite_double(words[k].text);
      if (!value) fail(at(line, words[k].offset), what + ": " + number_error(words[k].text));
      xy[k] = *value;
    }
    return {xy[0], xy[1]};
  }

  // "!<kind> <n>", e.g. "!Start Building 3": returns n and the line. `expected` shows what
  // should be there, `context` (", ...") why.
  std::pair<long long, Line> marker(const std::string& kind, const std::string& expected,
                                    const std::string& context = "") {
    const Line& line = next_meaningful("'" + expected + "'" + context);
    const std::string_view content = trim_blanks(line.text);
    const std::string prefix = "!" + kind;
    std::optional<std::int64_t> number;
    if (starts_with(content, prefix)) number = parse_int64(content.substr(prefix.size()));
    if (!number || content.size() == prefix.size() ||
        kBlanks.find(content[prefix.size()]) == std::string_view::npos) {
      fail(at(line),
           "expected '" + expected + "'" + context + ", got '" + std::string(content) + "'");
    }
    return {static_cast<long long>(*number), line};
  }

 private:
  static bool is_marker(std::string_view content) {
    return starts_with(content, "!Start ") || starts_with(content, "!End ") ||
           starts_with(content, "!Start\t") || starts_with(content, "!End\t");
  }

  std::string path_;
  std::vector<Line> lines_;
  std::size_t next_ = 0;
};

std::string building_field(long long id, const char* field) {
  return std::string(field) + " of building " + std::to_string(id);
}

// "Height [m] of building 3 must be a positive number of metres, got -2".
void require_positive(const QuicLineReader::LocatedNumber& number, const std::string& what) {
  if (!(number.value > 0)) {
    throw InputError(number.where, what + " must be a positive number of metres, got " +
                                       format_number(number.value));
  }
}

}  // namespace

QuicBuildingsFile parse_quic_buildings(const std::string& path, std::string_view text) {
  QuicLineReader reader(path, text);
  QuicBuildingsFile file;
  file.path = path;

  // Step 1: "!QUIC <version>".
  {
    const Line& first = reader.first_line();
    const std::string_view content = trim_blanks(first.text);
    if (!starts_with(content, "!QUIC")) {
      reader.fail(reader.at(first),
                  "expected '!QUIC <version>' on the first line of a "
                  "QU_buildings.inp file, got '" +
                      std::string(content) + "'");
    }
    const std::string_view version = trim_blanks(content.substr(5));
    if (version != "5.92" && version != "6.01" && version != "6.1") {
      const std::size_t column = first.text.find(version.empty() ? "!QUIC" : version);
      reader.fail(reader.at(first, version.empty() ? 0 : column),
                  "unsupported QUIC version '" + std::string(version) +
                      "'; supported: " + std::string(kSupportedQuicVersions));
    }
    file.version = std::string(version);
  }

  // Step 2: the header counts.
  file.wall_roughness_m = reader.number("Wall roughness length (m)").value;
  const auto building_count = reader.integer("Number of Buildings");
  if (building_count.value < 0) {
    reader.fail(building_count.where, "Number of Buildings must not be negative, got " +
                                          std::to_string(building_count.value));
  }
  const auto polygon_node_count = reader.integer("Number of Polygon Building Nodes");
  if (polygon_node_count.value < 0) {
    reader.fail(polygon_node_count.where,
                "Number of Polygon Building Nodes must not be negative, got " +
                    std::to_string(polygon_node_count.value));
  }

  // Step 3: the buildings.
  long long polygon_nodes_seen = 0;
  for (long long index = 1; index <= building_count.value; ++index) {
    const auto [id, start_line] =
        reader.marker("Start Building", "!Start Building <n>",
                      " (building " + std::to_string(index) + " of the " +
                          std::to_string(building_count.value) + " given by Number of Buildings)");
    if (id < 0 || id > std::numeric_limits<int>::max()) {
      reader.fail(reader.at(start_line),
                  "building number " + std::to_string(id) + " must be a non-negative integer");
    }
    QuicBuilding building;
    building.id = static_cast<int>(id);
    building.where = reader.at(start_line);

    reader.integer(building_field(id, "Group ID"));
    const auto geometry = reader.integer(building_field(id, "Geometry"));
    const auto type = reader.integer(building_field(id, "Building Type"));
    if (type.value != 1 && type.value != 2) {
      reader.fail(type.where, "unsupported Building Type " + std::to_string(type.value) +
                                  " of building " + std::to_string(id) +
                                  "; supported: 1 (solid), 2 (canopy, skipped)");
    }
    const bool canopy = type.value == 2;
    if (canopy) reader.number(building_field(id, "Attenuation Coefficient"));
    if (geometry.value != 1 && geometry.value != 2 && geometry.value != 6) {
      reader.fail(geometry.where,
                  "unsupported Geometry " + std::to_string(geometry.value) + " of building " +
                      std::to_string(id) +
                      "; supported: 1 (rectangular), 2 (elliptical, read as its bounding box), "
                      "6 (polygon)");
    }
    building.geometry = static_cast<QuicGeometry>(geometry.value);

    const auto height = reader.number(building_field(id, "Height [m]"));
    require_positive(height, building_field(id, "Height [m]"));
    const auto base = reader.number(building_field(id, "Base Height (Zfo) [m]"));
    if (base.value < 0) {
      reader.fail(base.where, building_field(id, "Base Height (Zfo) [m]") +
                                  " must not be negative, got " + format_number(base.value));
    }
    building.height_m = height.value;
    building.base_height_m = base.value;
    reader.number(building_field(id, "Centroid X [m]"));
    reader.number(building_field(id, "Centroid Y [m]"));

    if (building.geometry == QuicGeometry::polygon) {
      const auto polygons = reader.integer(building_field(id, "Number of Polygons"));
      if (polygons.value < 1) {
        reader.fail(polygons.where, building_field(id, "Number of Polygons") +
                                        " must be at least 1, got " +
                                        std::to_string(polygons.value));
      }
      if (polygons.value > 1) {
        reader.fail(polygons.where,
                    "building " + std::to_string(id) + " has " + std::to_string(polygons.value) +
                        " polygons; only single-polygon buildings are supported (not yet "
                        "buildings with courtyards or several parts)");
      }
      const std::string polygon_start = "!Start Polygon 1";
      const auto [polygon_number, polygon_line] = reader.marker("Start Polygon", polygon_start);
      if (polygon_number != 1) {
        reader.fail(reader.at(polygon_line), "expected '" + polygon_start + "', got '" +
                                                 std::string(trim_blanks(polygon_line.text)) + "'");
      }
      building.nodes_where = reader.at(polygon_line);
      const auto node_count = reader.integer(building_field(id, "Number of Nodes"));
      if (node_count.value < 1) {
        reader.fail(node_count.where, building_field(id, "Number of Nodes") +
                                          " must be positive, got " +
                                          std::to_string(node_count.value));
      }
      for (long long k = 1; k <= node_count.value; ++k) {
        building.nodes_m.push_back(reader.node("node " + std::to_string(k) + " of the " +
                                               std::to_string(node_count.value) + " of building " +
                                               std::to_string(id)));
      }
      polygon_nodes_seen += node_count.value;
      const auto [end_number, end_line] = reader.marker("End Polygon", "!End Polygon 1");
      if (end_number != 1) {
        reader.fail(reader.at(end_line), "expected '!End Polygon 1', got '" +
                                             std::string(trim_blanks(end_line.text)) + "'");
      }
    } else {
      const auto xfo = reader.number(building_field(id, "Xfo [m]"));
      const auto yfo = reader.number(building_field(id, "Yfo [m]"));
      const auto length = reader.number(building_field(id, "Length [m]"));
      require_positive(length, building_field(id, "Length [m]"));
      const auto width = reader.number(building_field(id, "Width [m]"));
      require_positive(width, building_field(id, "Width [m]"));
      const auto rotation = reader.number(building_field(id, "Rotation [deg]"));
      building.xfo_m = xfo.value;
      building.yfo_m = yfo.value;
      building.length_m = length.value;
      building.width_m = width.value;
      building.rotation_deg = rotation.value;
    }

    const std::string building_end = "!End Building " + std::to_string(id);
    const auto [end_id, end_line] = reader.marker("End Building", building_end);
    if (end_id != id) {
      reader.fail(reader.at(end_line), "expected '" + building_end + "', got '" +
                                           std::string(trim_blanks(end_line.text)) + "'");
    }
    if (canopy) {
      ++file.canopies_skipped;
    } else {
      file.buildings.push_back(std::move(building));
    }
  }

  // Step 4: the counts must agree with what was read.
  if (const auto extra = reader.peek_meaningful()) {
    reader.fail(reader.at(*extra), "unexpected '" + std::string(trim_blanks(extra->text)) +
                                       "' after the last building (Number of Buildings is " +
                                       std::to_string(building_count.value) + ")");
  }
  if (polygon_nodes_seen != polygon_node_count.value) {
    reader.fail(polygon_node_count.where, "Number of Polygon Building Nodes is " +
                                              std::to_string(polygon_node_count.value) +
                                              " but the polygon buildings have " +
                                              std::to_string(polygon_nodes_seen) + " nodes in all");
  }
  return file;
}

QuicBuildingsFile read_quic_buildings(const std::filesystem::path& path) {
  return parse_quic_buildings(path.string(), read_text_file(path, "QUIC buildings file"));
}

Vec2 quic_box_corner(const QuicBuilding& building) {
  const Vec2 e_length = unit_direction_deg(building.rotation_deg);
  const Vec2 e_width{-e_length.y, e_length.x};
  return Vec2{building.xfo_m, building.yfo_m} - e_width * (0.5 * building.width_m);
}

}  // namespace urbanray::scene
