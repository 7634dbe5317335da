#include "scene/cityjson_reader.h"

#include <cpl_string.h>
#include <cpl_vsi.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>

#include "core/input_error.h"
#include "core/number_format.h"
#include "core/number_parsing.h"
#include "core/planar_region.h"
#include "core/text_location.h"
#include "scene/city_hull.h"
#include "scene/input_kind.h"

namespace urbanray::scene {
namespace {

using nlohmann::json;

FileLocation location_at_offset(const std::string& path, const std::string& text,
                                std::size_t offset) {
  return location_at(path, text, line_starts_of(text), offset);
}

// Where an object is written: its id's first appearance as a key (nlohmann-json keeps no
// positions), else the file's start.
FileLocation location_of_id(const std::string& path, const std::string& text,
                            const std::string& id) {
  const std::size_t at = text.find("\"" + id + "\"");
  return location_at_offset(path, text, at == std::string::npos ? 0 : at);
}

// The JSON document in text[first_offset, last_offset).
json parsed(const std::string& path, const std::string& text, std::size_t first_offset,
            std::size_t last_offset) {
  try {
    return json::parse(text.begin() + static_cast<std::ptrdiff_t>(first_offset),
                       text.begin() + static_cast<std::ptrdiff_t>(last_offset));
  } catch (const json::parse_error& error) {
    const std::size_t byte = error.byte > 0 ? error.byte - 1 : 0;
    std::string what = error.what();
    if (const std::size_t colon = what.find(": "); colon != std::string::npos) {
      what.erase(0, what.find(": ", colon + 2) != std::string::npos ? what.find(": ", colon + 2) + 2
                                                                    : colon + 2);
    }
    throw InputError(location_at_offset(path, text, first_offset + byte),
                     "malformed JSON in the CityJSON file: " + what);
  }
}

// The vertex transform of CityJSON 1.1 and 2.0 (optional in 1.0): real = int * scale +
// translate. Points are kept relative to `translate` (CityModel: near the origin).
struct Transform {
  std::array<double, 3> scale{1, 1, 1};
  std::array<double, 3> translate{0, 0, 0};
};

std::optional<HullSurfaceKind> semantic_kind(const std::string& type, bool& closure) {
  closure = false;
  if (type == "RoofSurface" || type == "OuterFloorSurface") return HullSurfaceKind::roof;
  if (type == "WallSurface" || type == "Window" || type == "Door") return HullSurfaceKind::wall;
  if (type == "GroundSurface" || type == "OuterCeilingSurface") return HullSurfaceKind::floor;
  if (type == "ClosureSurface") closure = true;
  return std::nullopt;
}

std::string lod_text(const json& geometry) {
  const auto it = geometry.find("lod");
  if (it == geometry.end()) return "";
  if (it->is_string()) return it->get<std::string>();
  if (it->is_number()) return format_number(it->get<double>());
  return "";
}

double lod_value(const std::string& lod) { return parse_finite_double(lod).value_or(-1.0); }

// Whether a geometry's LoD is the one asked for: equal, or of its family ("2" takes "2.2").
bool lod_matches(const std::string& lod, const std::string& wanted) {
  return lod == wanted ||
         (wanted.find('.') == std::string::npos && lod.rfind(wanted + ".", 0) == 0);
}

class Reader {
 public:
  Reader(const std::string& path, const std::string& text, const CityModelOptions& options,
         CityModel& model)
      : path_(path), text_(text), options_(options), model_(model) {}

  void read_header(const json& root) {
    const std::string version = root.value("version", "");
    if (version != "1.0" && version != "1.1" && version != "2.0") {
      throw InputError(location_of_id(path_, text_, "version"),
                       "CityJSON version \"" + version +
                           "\" is not one urbanray reads; it reads 1.0, 1.1 and 2.0");
    }
    if (const auto t = root.find("transform"); t != root.end()) {
      for (int i = 0; i < 3; ++i) {
        transform_.scale[i] = t->at("scale").at(i).get<double>();
        transform_.translate[i] = t->at("translate").at(i).get<double>();
      }
    }
    model_.reference_m = {transform_.translate[0], transform_.translate[1],
                          transform_.translate[2]};
    if (const auto metadata = root.find("metadata"); metadata != root.end()) {
      const std::string crs = metadata->value("referenceSystem", "");
      // "https://www.opengis.net/def/crs/EPSG/0/7415" (1.1, 2.0) or "urn:ogc:def:crs:EPSG::7415"
      if (const std::size_t epsg = crs.find("EPSG"); epsg != std::string::npos) {
        const std::size_t last = crs.find_last_of("/:");
        model_.crs = "EPSG:" + crs.substr(last + 1);
      }
    }
    if (const auto templates = root.find("geometry-templates"); templates != root.end()) {
      templates_ = &*templates;
    }
  }

  // The objects of one JSON document (a whole file, or one CityJSONSeq feature) with its
  // vertices.
  void read_objects(const json& objects, const json& vertices) {
    vertices_.clear();
    vertices_.reserve(vertices.size());
    for (const json& v : vertices) {
      vertices_.push_back({v.at(0).get<double>() * transform_.scale[0],
                           v.at(1).get<double>() * transform_.scale[1],
                           v.at(2).get<double>() * transform_.scale[2]});
    }
    for (const auto& [id, object] : objects.items()) {
      const std::string type = object.value("type", "");
      if (type == "BuildingPart") {
        read_building(id, object,
                      object.contains("parents") ? object["parents"].at(0).get<std::string>() : "");
      } else if (type == "Building") {
        // A building with parts is its parts; its own geometry (often a footprint) is not
        // used besides them.
        bool has_parts = false;
        if (const auto children = object.find("children"); children != object.end()) {
          for (const json& child : *children) {
            const auto it = objects.find(child.get<std::string>());
            if (it != objects.end() && it->value("type", "") == "BuildingPart") has_parts = true;
          }
        }
        if (!has_parts)
          read_building(id, object, "");
        else
          parents_[id] = attributes_of(id, object);
      } else if (type == "TINRelief") {
        read_relief(id, object);
      } else if (const auto cover = ground_cover_type(type)) {
        read_ground_cover(id, object, *cover);
      } else {
        ++not_imported_[type];
      }
    }
  }

  void finish(std::vector<std::string>& warnings) {
    // Parts take their parent's attributes where they have none of their own.
    for (ModelBuilding& building : model_.buildings) {
      if (building.parent_id.empty()) continue;
      const auto it = parents_.find(building.parent_id);
      if (it == parents_.end()) continue;
      BuildingAttributes& a = building.attributes;
      const BuildingAttributes& p = it->second;
      if (a.function.empty()) a.function = p.function;
      if (!a.year_of_construction) a.year_of_construction = p.year_of_construction;
      if (!a.storeys_above_ground) a.storeys_above_ground = p.storeys_above_ground;
      if (a.roof_type.empty()) a.roof_type = p.roof_type;
    }
    for (std::string& warning : not_imported_warnings(path_, not_imported_)) {
      warnings.push_back(std::move(warning));
    }
  }

 private:
  BuildingAttributes attributes_of(const std::string& id, const json& object) const {
    BuildingAttributes attributes;
    attributes.source_id = id;
    const auto found = object.find("attributes");
    if (found == object.end() || !found->is_object()) return attributes;
    const json& a = *found;
    auto text = [&](const char* key) -> std::string {
      const auto it = a.find(key);
      if (it == a.end() || it->is_null()) return "";
      return it->is_string() ? it->get<std::string>() : it->dump();
    };
    auto number = [&](const char* key) -> std::optional<double> {
      const auto it = a.find(key);
      if (it == a.end()) return std::nullopt;
      if (it->is_number()) return it->get<double>();
      if (it->is_string()) return parse_finite_double(it->get<std::string>());
      return std::nullopt;
    };
    attributes.function = text("function");
    attributes.roof_type = text("roofType");
    if (const auto year = number("yearOfConstruction"))
      attributes.year_of_construction = int(*year);
    if (const auto storeys = number("storeysAboveGround"))
      attributes.storeys_above_ground = int(*storeys);
    attributes.measured_height_m = number("measuredHeight");
    return attributes;
  }

  [[noreturn]] void fail(const std::string& id, const std::string& message) const {
    throw InputError(location_of_id(path_, text_, id), "CityObject \"" + id + "\": " + message);
  }

  Vec3 vertex(const std::string& id, const json& index) const {
    if (!index.is_number_integer() || index.get<std::int64_t>() < 0 ||
        index.get<std::size_t>() >= vertices_.size()) {
      fail(id, "vertex index " + index.dump() + " is out of range (the file has " +
                   std::to_string(vertices_.size()) + " vertices)");
    }
    return vertices_[index.get<std::size_t>()];
  }

  // The geometry to use: the one of the chosen LoD (or the highest). Null when none.
  const json* chosen_geometry(const json& object, std::string& lod, bool any_lod = false) const {
    const json* best = nullptr;
    double best_value = -1e9;
    const auto geometries = object.find("geometry");
    if (geometries == object.end()) return nullptr;
    for (const json& geometry : *geometries) {
      std::string this_lod = lod_text(geometry);
      if (geometry.value("type", "") == "GeometryInstance" && templates_ != nullptr) {
        const auto index = geometry.value("template", std::size_t{0});
        if (index < templates_->at("templates").size())
          this_lod = lod_text(templates_->at("templates").at(index));
      }
      if (!any_lod && !options_.lod.empty() && !lod_matches(this_lod, options_.lod)) continue;
      const double value = lod_value(this_lod);
      if (best == nullptr || value > best_value) {
        best = &geometry;
        best_value = value;
        lod = this_lod;
      }
    }
    return best;
  }

  void read_building(const std::string& id, const json& object, const std::string& parent_id) {
    std::string lod;
    const json* geometry = chosen_geometry(object, lod);
    std::vector<RawPolygon> raw;
    bool solid = false;
    if (geometry != nullptr) read_geometry(id, *geometry, raw, solid);
    add_model_building(model_, attributes_of(id, object), parent_id, std::move(raw), solid);
  }

  // A TINRelief's triangles (its highest LoD): a TIN's or CompositeSurface's surfaces, each
  // outer ring a triangle, or a polygon cut into triangles seen from above.
  void read_relief(const std::string& id, const json& object) {
    std::string lod;
    const json* geometry = chosen_geometry(object, lod, /*any_lod=*/true);
    if (geometry == nullptr) return;
    const std::string type = geometry->value("type", "");
    if (type != "TIN" && type != "CompositeSurface" && type != "MultiSurface") {
      fail(id, "geometry type \"" + type +
                   "\" is not a relief's; expected TIN, CompositeSurface or MultiSurface");
    }
    if (model_.relief_id.empty()) model_.relief_id = id;
    for (const json& surface : geometry->at("boundaries")) {
      if (surface.empty()) continue;
      std::vector<Vec3> ring;
      for (const json& index : surface.at(0)) ring.push_back(vertex(id, index));
      if (ring.size() == 3) {
        model_.relief_triangles.push_back({ring[0], ring[1], ring[2]});
        continue;
      }
      if (ring.size() < 3) continue;
      PolygonWithHoles flat;
      for (const Vec3& p : ring) flat.outer.push_back({p.x, p.y});
      // The triangulation uses the ring's own vertices: find each one's height again.
      for (const auto& triangle : triangulated(flat)) {
        std::array<Vec3, 3> lifted;
        for (int k = 0; k < 3; ++k) {
          const Vec3* nearest = &ring.front();
          double best = std::numeric_limits<double>::infinity();
          for (const Vec3& p : ring) {
            const double d = std::hypot(p.x - triangle[k].x, p.y - triangle[k].y);
            if (d < best) best = d, nearest = &p;
          }
          lifted[k] = {triangle[k].x, triangle[k].y, nearest->z};
        }
        model_.relief_triangles.push_back(lifted);
      }
    }
  }

  // A ground cover (a road, a lawn, a pond): its surfaces of the highest LoD seen from
  // above, each made valid. Surfaces seen edge-on (walls of a solid) add nothing.
  void read_ground_cover(const std::string& id, const json& object, GroundCoverType type) {
    std::string lod;
    const json* geometry = chosen_geometry(object, lod, /*any_lod=*/true);
    if (geometry == nullptr) return;
    std::vector<RawPolygon> raw;
    bool solid = false;
    read_geometry(id, *geometry, raw, solid);
    PlanarRegion pieces;
    for (const RawPolygon& polygon : raw) {
      PolygonWithHoles flat;
      for (std::size_t r = 0; r < polygon.rings.size(); ++r) {
        std::vector<Vec2> ring;
        ring.reserve(polygon.rings[r].size());
        for (const Vec3& p : polygon.rings[r]) ring.push_back({p.x, p.y});
        if (r == 0)
          flat.outer = std::move(ring);
        else
          flat.holes.push_back(std::move(ring));
      }
      for (PolygonWithHoles& valid : made_valid(flat)) pieces.push_back(std::move(valid));
    }
    if (pieces.empty()) return;
    // Not merged: the pieces are burnt onto the land cover with one material, so overlaps
    // between them change nothing, and a union per object would cost more than the rest of
    // the import (GEOS snap-rounds every overlay).
    model_.ground_covers.push_back({type, id, std::move(pieces)});
  }

  // A surface ([ring][vertex]) with its semantic value (index into `surfaces`, or null).
  void add_surface(const std::string& id, const json& surface, const json* value,
                   const json* surfaces, const std::function<Vec3(const json&)>& point,
                   std::vector<RawPolygon>& raw) const {
    RawPolygon polygon;
    if (value != nullptr && value->is_number_integer() && surfaces != nullptr) {
      const auto index = value->get<std::size_t>();
      if (index >= surfaces->size()) fail(id, "semantic surface index out of range");
      bool closure = false;
      polygon.kind = semantic_kind(surfaces->at(index).value("type", ""), closure);
      if (closure) return;  // a virtual surface closing a solid: not a real boundary
    }
    for (const json& ring : surface) {
      std::vector<Vec3> points;
      points.reserve(ring.size());
      for (const json& index : ring) points.push_back(point(index));
      polygon.rings.push_back(std::move(points));
    }
    if (!polygon.rings.empty()) raw.push_back(std::move(polygon));
  }

  void read_geometry(const std::string& id, const json& geometry, std::vector<RawPolygon>& raw,
                     bool& solid) const {
    const std::string type = geometry.value("type", "");
    if (type == "GeometryInstance") {
      read_instance(id, geometry, raw, solid);
      return;
    }
    read_boundaries(
        id, geometry, [&](const json& index) { return vertex(id, index); }, raw, solid);
  }

  void read_boundaries(const std::string& id, const json& geometry,
                       const std::function<Vec3(const json&)>& point, std::vector<RawPolygon>& raw,
                       bool& solid) const {
    const std::string type = geometry.value("type", "");
    const json& boundaries = geometry.at("boundaries");
    const json* surfaces = nullptr;
    const json* values = nullptr;
    if (const auto semantics = geometry.find("semantics"); semantics != geometry.end()) {
      surfaces = &semantics->at("surfaces");
      values = &semantics->at("values");
    }
    auto value_at = [](const json* array, std::size_t i) -> const json* {
      return array != nullptr && array->is_array() && i < array->size() ? &(*array)[i] : nullptr;
    };
    if (type == "MultiSurface" || type == "CompositeSurface") {
      for (std::size_t s = 0; s < boundaries.size(); ++s)
        add_surface(id, boundaries[s], value_at(values, s), surfaces, point, raw);
    } else if (type == "Solid") {
      solid = true;
      if (boundaries.empty()) return;  // only the outer shell bounds the building
      const json* shell_values = value_at(values, 0);
      for (std::size_t s = 0; s < boundaries[0].size(); ++s)
        add_surface(id, boundaries[0][s], value_at(shell_values, s), surfaces, point, raw);
    } else if (type == "MultiSolid" || type == "CompositeSolid") {
      solid = true;
      for (std::size_t d = 0; d < boundaries.size(); ++d) {
        if (boundaries[d].empty()) continue;
        const json* shell_values = value_at(value_at(values, d), 0);
        for (std::size_t s = 0; s < boundaries[d][0].size(); ++s)
          add_surface(id, boundaries[d][0][s], value_at(shell_values, s), surfaces, point, raw);
      }
    } else {
      fail(id, "geometry type \"" + type +
                   "\" is not a building's; expected MultiSurface, CompositeSurface, Solid, "
                   "MultiSolid, CompositeSolid or GeometryInstance");
    }
  }

  // A template placed by its 4 x 4 matrix (row-major) at its reference point.
  void read_instance(const std::string& id, const json& instance, std::vector<RawPolygon>& raw,
                     bool& solid) const {
    if (templates_ == nullptr)
      fail(id, "a GeometryInstance but the file has no geometry-templates");
    const json& templates = templates_->at("templates");
    const json& template_vertices = templates_->at("vertices-templates");
    const auto index = instance.at("template").get<std::size_t>();
    if (index >= templates.size())
      fail(id, "template index " + std::to_string(index) + " out of range");
    const Vec3 reference = vertex(id, instance.at("boundaries").at(0));
    std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    if (const auto matrix = instance.find("transformationMatrix"); matrix != instance.end()) {
      for (std::size_t i = 0; i < 16; ++i) m[i] = matrix->at(i).get<double>();
    }
    auto point = [&](const json& i) {
      if (!i.is_number_integer() || i.get<std::size_t>() >= template_vertices.size())
        fail(id, "template vertex index " + i.dump() + " out of range");
      const json& v = template_vertices[i.get<std::size_t>()];
      const double x = v.at(0).get<double>(), y = v.at(1).get<double>(), z = v.at(2).get<double>();
      return reference + Vec3{m[0] * x + m[1] * y + m[2] * z + m[3],
                              m[4] * x + m[5] * y + m[6] * z + m[7],
                              m[8] * x + m[9] * y + m[10] * z + m[11]};
    };
    read_boundaries(id, templates.at(index), point, raw, solid);
  }

  const std::string& path_;
  const std::string& text_;
  const CityModelOptions& options_;
  CityModel& model_;
  Transform transform_;
  const json* templates_ = nullptr;
  std::vector<Vec3> vertices_;
  std::map<std::string, std::size_t> not_imported_;
  std::map<std::string, BuildingAttributes> parents_;
};

}  // namespace

std::string city_model_text(const std::string& path, const std::string& bytes) {
  if (input_format(bytes) != InputFormat::zip) return bytes;
  const std::string archive = "/vsizip/" + path;
  char** entries = VSIReadDirRecursive(archive.c_str());
  std::string chosen;
  for (char** entry = entries; entry != nullptr && *entry != nullptr; ++entry) {
    const std::string name = *entry;
    if (chosen.empty() && (name.ends_with(".json") || name.ends_with(".jsonl"))) chosen = name;
  }
  CSLDestroy(entries);
  if (chosen.empty()) {
    throw InputError(FileLocation{path, 1, 1},
                     "the zip archive holds no .json or .jsonl file (a CityJSON model zipped)");
  }
  VSILFILE* file = VSIFOpenL((archive + "/" + chosen).c_str(), "rb");
  if (file == nullptr) {
    throw InputError(FileLocation{path, 1, 1}, "cannot read " + chosen + " inside the zip archive");
  }
  std::string text;
  char buffer[1 << 16];
  for (std::size_t n; (n = VSIFReadL(buffer, 1, sizeof buffer, file)) > 0;) text.append(buffer, n);
  VSIFCloseL(file);
  return text;
}

bool is_city_json(const std::string& text) { return input_format(text) == InputFormat::city_json; }

CityModel read_city_json(const std::string& path, const std::string& text,
                         const CityModelOptions& options, std::vector<std::string>& warnings) {
  CityModel model;
  model.path = path;
  model.lod = options.lod;
  Reader reader(path, text, options, model);
  try {
    // CityJSONSeq: the first line is the header (a CityJSON object without objects), each
    // further line a CityJSONFeature with its own vertices.
    const std::size_t first_newline = text.find('\n');
    const bool sequence =
        first_newline != std::string::npos && text.find("\"CityJSONFeature\"") != std::string::npos;
    if (sequence) {
      const json header = parsed(path, text, 0, first_newline);
      reader.read_header(header);
      std::size_t start = first_newline + 1;
      while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        if (text.find_first_not_of(" \t\r", start) < end) {
          const json feature = parsed(path, text, start, end);
          reader.read_objects(feature.at("CityObjects"), feature.at("vertices"));
        }
        start = end + 1;
      }
    } else {
      const json root = parsed(path, text, 0, text.size());
      for (const char* key : {"CityObjects", "vertices"}) {
        if (!root.contains(key)) {
          throw InputError(FileLocation{path, 1, 1},
                           std::string("not a CityJSON model: it has no \"") + key +
                               "\" (a CityJSON file has \"type\", \"version\", \"CityObjects\" "
                               "and \"vertices\")");
        }
      }
      reader.read_header(root);
      reader.read_objects(root.at("CityObjects"), root.at("vertices"));
    }
  } catch (const json::exception& error) {
    // A member missing or of the wrong type (json::out_of_range, json::type_error).
    throw InputError(FileLocation{path, 1, 1},
                     std::string("not a valid CityJSON model: ") + error.what());
  }
  reader.finish(warnings);
  for (std::string& warning : repair_warnings(model)) warnings.push_back(std::move(warning));
  return model;
}

}  // namespace urbanray::scene
