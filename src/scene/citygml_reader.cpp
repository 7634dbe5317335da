#include "scene/citygml_reader.h"

#include <citygml/citygml.h>
#include <citygml/citygmllogger.h>
#include <citygml/citymodel.h>
#include <citygml/cityobject.h>
#include <citygml/geometry.h>
#include <citygml/linearring.h>
#include <citygml/polygon.h>
#include <pugixml.hpp>

#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

#include "core/input_error.h"
#include "core/number_parsing.h"
#include "core/xml_file.h"
#include "scene/city_hull.h"
#include "scene/input_kind.h"

namespace urbanray::scene {
namespace {

using citygml::CityObject;
using CityObjectsType = citygml::CityObject::CityObjectsType;

// libcitygml's messages, kept so that a failed parse says why (with Xerces' line numbers).
// Its base class has a non-virtual destructor; the logger is owned by a shared_ptr of the
// derived type, so it is destroyed as what it is.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
class CollectingLogger final : public citygml::CityGMLLogger {
 public:
  CollectingLogger() : citygml::CityGMLLogger(LOGLEVEL::LL_ERROR) {}
  void log(LOGLEVEL level, const std::string& message, const char* /*file*/,
           int /*line*/) const override {
    if (level < LOGLEVEL::LL_ERROR) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    if (errors_.size() < 3) errors_.push_back(message);
  }
  std::string errors() const {
    std::string text;
    for (const std::string& e : errors_) text += (text.empty() ? "" : "; ") + e;
    return text;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::vector<std::string> errors_;
};
#pragma GCC diagnostic pop

std::optional<HullSurfaceKind> surface_kind(CityObjectsType type, bool& closure) {
  closure = type == CityObjectsType::COT_ClosureSurface;
  switch (type) {
    case CityObjectsType::COT_RoofSurface:
    case CityObjectsType::COT_OuterFloorSurface: return HullSurfaceKind::roof;
    case CityObjectsType::COT_WallSurface:
    case CityObjectsType::COT_Door:
    case CityObjectsType::COT_Window: return HullSurfaceKind::wall;
    case CityObjectsType::COT_GroundSurface:
    case CityObjectsType::COT_OuterCeilingSurface: return HullSurfaceKind::floor;
    default: return std::nullopt;
  }
}

std::optional<HullSurfaceKind> geometry_kind(citygml::Geometry::GeometryType type, bool& closure) {
  using GT = citygml::Geometry::GeometryType;
  closure = type == GT::GT_Closure;
  switch (type) {
    case GT::GT_Roof:
    case GT::GT_OuterFloor: return HullSurfaceKind::roof;
    case GT::GT_Wall: return HullSurfaceKind::wall;
    case GT::GT_Ground:
    case GT::GT_OuterCeiling: return HullSurfaceKind::floor;
    default: return std::nullopt;
  }
}

struct Collected {
  std::map<unsigned, std::vector<RawPolygon>> by_lod;  // polygons of each LoD
};

class Reader {
 public:
  Reader(const CityModelOptions& options, CityModel& model) : options_(options), model_(model) {}

  void read(const CityObject& object, const std::string& parent_id) {
    const CityObjectsType type = object.getType();
    if (type != CityObjectsType::COT_Building && type != CityObjectsType::COT_BuildingPart) {
      ++not_imported_[object.getTypeAsString()];
      return;
    }
    // A building with parts is its parts (as in CityJSON).
    bool has_parts = false;
    for (unsigned i = 0; i < object.getChildCityObjectsCount(); ++i) {
      if (object.getChildCityObject(i).getType() == CityObjectsType::COT_BuildingPart) {
        has_parts = true;
        read(object.getChildCityObject(i), object.getId());
      }
    }
    if (has_parts) return;
    Collected collected;
    collect(object, std::nullopt, collected, true);
    std::vector<RawPolygon> chosen;
    for (auto& [lod, polygons] : collected.by_lod) {
      const bool wanted =
          options_.lod.empty() ? true : std::to_string(lod) == options_.lod.substr(0, 1);
      if (wanted) chosen = std::move(polygons);  // ascending: the highest wanted LoD stays
    }
    BuildingAttributes attributes = attributes_of(object);
    if (chosen.empty()) {
      lod0_pending_.push_back({attributes, parent_id});
      return;
    }
    add_model_building(model_, std::move(attributes), parent_id, relative(std::move(chosen)), true);
  }

  // Buildings libcitygml gave no geometry: LoD0 footprints with their roof edges, extruded.
  void read_lod0(const pugi::xml_document& document) {
    if (lod0_pending_.empty()) return;
    std::map<std::string, pugi::xml_node> by_id;
    for (const pugi::xpath_node& node : document.select_nodes("//*[@gml:id]")) {
      by_id.emplace(node.node().attribute("gml:id").value(), node.node());
    }
    for (Pending& pending : lod0_pending_) {
      const auto it = by_id.find(pending.attributes.source_id);
      std::vector<Vec3> footprint, roof_edge;
      if (it != by_id.end()) {
        footprint = first_ring(it->second, "lod0FootPrint");
        roof_edge = first_ring(it->second, "lod0RoofEdge");
      }
      std::vector<RawPolygon> prism;
      if (footprint.size() >= 3) {
        double base = footprint.front().z;
        double top = roof_edge.empty() ? base : roof_edge.front().z;
        if (!(top > base) && pending.attributes.measured_height_m)
          top = base + *pending.attributes.measured_height_m;
        if (top > base) prism = extruded(footprint, base, top);
      }
      add_model_building(model_, pending.attributes, pending.parent_id, relative(std::move(prism)),
                         true);
    }
  }

  void finish(const std::string& path, std::vector<std::string>& warnings) const {
    for (std::string& warning : not_imported_warnings(path, not_imported_)) {
      warnings.push_back(std::move(warning));
    }
  }

 private:
  struct Pending {
    BuildingAttributes attributes;
    std::string parent_id;
  };

  static std::string attribute(const CityObject& object, const char* name) {
    for (const auto& [key, value] : object.getAttributes()) {
      // "bldg:measuredheight", "measuredHeight": compared without prefix or case.
      std::string bare = key.substr(key.find(':') == std::string::npos ? 0 : key.find(':') + 1);
      for (char& c : bare) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (bare == name) return value.asString();
    }
    return "";
  }
  static std::optional<double> number(const std::string& text) { return parse_finite_double(text); }
  static BuildingAttributes attributes_of(const CityObject& object) {
    BuildingAttributes a;
    a.source_id = object.getId();
    a.function = attribute(object, "function");
    a.roof_type = attribute(object, "rooftype");
    if (const auto year = number(attribute(object, "yearofconstruction")))
      a.year_of_construction = static_cast<int>(*year);
    if (const auto storeys = number(attribute(object, "storeysaboveground")))
      a.storeys_above_ground = static_cast<int>(*storeys);
    a.measured_height_m = number(attribute(object, "measuredheight"));
    return a;
  }

  void add_geometry(const citygml::Geometry& geometry, std::optional<HullSurfaceKind> kind,
                    bool closure, Collected& out) {
    bool geometry_closure = false;
    const std::optional<HullSurfaceKind> own = geometry_kind(geometry.getType(), geometry_closure);
    if (closure || geometry_closure) return;
    if (!kind) kind = own;
    for (unsigned p = 0; p < geometry.getPolygonsCount(); ++p) {
      const auto polygon = geometry.getPolygon(p);
      if (!polygon || !polygon->exteriorRing()) continue;
      RawPolygon raw;
      raw.kind = kind;
      raw.rings.push_back(points(polygon->exteriorRing()->getVertices()));
      for (const auto& ring : polygon->interiorRings())
        raw.rings.push_back(points(ring->getVertices()));
      out.by_lod[geometry.getLOD()].push_back(std::move(raw));
    }
    for (unsigned g = 0; g < geometry.getGeometriesCount(); ++g) {
      add_geometry(geometry.getGeometry(g), kind, false, out);
    }
  }

  // The object's geometries and those of its boundary surfaces (not of its parts or
  // installations).
  void collect(const CityObject& object, std::optional<HullSurfaceKind> kind, Collected& out,
               bool is_building) {
    bool closure = false;
    if (!is_building) {
      if (const auto k = surface_kind(object.getType(), closure)) kind = k;
      if (closure) return;
    }
    for (unsigned g = 0; g < object.getGeometriesCount(); ++g) {
      add_geometry(object.getGeometry(g), kind, false, out);
    }
    for (unsigned c = 0; c < object.getChildCityObjectsCount(); ++c) {
      const CityObject& child = object.getChildCityObject(c);
      const CityObjectsType type = child.getType();
      if (type == CityObjectsType::COT_BuildingPart ||
          type == CityObjectsType::COT_BuildingInstallation)
        continue;
      collect(child, kind, out, false);
    }
  }

  static std::vector<Vec3> points(const std::vector<TVec3d>& vertices) {
    std::vector<Vec3> out;
    out.reserve(vertices.size());
    for (const TVec3d& v : vertices) out.push_back({v.x, v.y, v.z});
    return out;
  }

  // The first ring under the named LoD0 property: its gml:posList or gml:pos points.
  static std::vector<Vec3> first_ring(pugi::xml_node building, const char* property) {
    const std::string query = std::string(".//*[local-name()='") + property + "']";
    const pugi::xml_node node = building.select_node(query.c_str()).node();
    if (!node) return {};
    std::vector<double> values;
    for (const pugi::xpath_node& list :
         node.select_nodes(".//*[local-name()='posList' or local-name()='pos']")) {
      std::istringstream text(list.node().child_value());
      for (double v; text >> v;) values.push_back(v);
      if (std::string_view(list.node().name()).ends_with("posList")) break;
    }
    std::vector<Vec3> ring;
    for (std::size_t i = 0; i + 2 < values.size(); i += 3) {
      ring.push_back({values[i], values[i + 1], values[i + 2]});
    }
    return ring;
  }

  static std::vector<RawPolygon> extruded(std::vector<Vec3> footprint, double base, double top) {
    std::vector<Vec2> flat;
    for (const Vec3& p : footprint) flat.push_back({p.x, p.y});
    double twice = 0;
    for (std::size_t i = 0; i < flat.size(); ++i)
      twice += cross(flat[i], flat[(i + 1) % flat.size()]);
    if (twice < 0) std::reverse(flat.begin(), flat.end());
    if (flat.size() > 1 && flat.front() == flat.back()) flat.pop_back();
    std::vector<RawPolygon> prism;
    RawPolygon floor{{{}}, HullSurfaceKind::floor, {}}, roof{{{}}, HullSurfaceKind::roof, {}};
    for (auto it = flat.rbegin(); it != flat.rend(); ++it)
      floor.rings[0].push_back({it->x, it->y, base});
    for (const Vec2& p : flat) roof.rings[0].push_back({p.x, p.y, top});
    prism.push_back(floor);
    prism.push_back(roof);
    for (std::size_t i = 0; i < flat.size(); ++i) {
      const Vec2 a = flat[i], b = flat[(i + 1) % flat.size()];
      prism.push_back({{{{a.x, a.y, base}, {b.x, b.y, base}, {b.x, b.y, top}, {a.x, a.y, top}}},
                       HullSurfaceKind::wall,
                       {}});
    }
    return prism;
  }

  // Points relative to the model's reference (its first point, in whole metres), so that
  // they are cleaned near the origin.
  std::vector<RawPolygon> relative(std::vector<RawPolygon> polygons) {
    for (RawPolygon& polygon : polygons) {
      for (auto& ring : polygon.rings) {
        for (Vec3& p : ring) {
          if (!reference_set_) {
            model_.reference_m = {std::round(p.x), std::round(p.y), std::round(p.z)};
            reference_set_ = true;
          }
          p = p - model_.reference_m;
        }
      }
    }
    return polygons;
  }

  const CityModelOptions& options_;
  CityModel& model_;
  bool reference_set_ = false;
  std::map<std::string, std::size_t> not_imported_;
  std::vector<Pending> lod0_pending_;
};

// "EPSG:25833", "urn:ogc:def:crs,crs:EPSG:6.12:3068,crs:EPSG:6.12:5783" -> the first EPSG code.
std::string crs_of(const std::string& text) {
  const std::size_t attribute = text.find("srsName=\"");
  if (attribute == std::string::npos) return "";
  const std::size_t start = attribute + 9;
  const std::string name = text.substr(start, text.find('"', start) - start);
  const std::size_t epsg = name.find("EPSG");
  if (epsg == std::string::npos) {
    // The German surveying authorities' names (AdV), "urn:adv:crs:ETRS89_UTM32*DE_DHHN92_NH":
    // ETRS89 / UTM zone 32N or 33N are EPSG:25832 and EPSG:25833.
    for (const char* zone : {"32", "33"}) {
      if (name.find(std::string("ETRS89_UTM") + zone) != std::string::npos)
        return std::string("EPSG:258") + zone;
    }
    return "";
  }
  std::size_t digits = name.find_first_of("0123456789", epsg);
  // Skip a version ("EPSG:6.12:3068"): the code is the last number before a comma or the end.
  std::size_t end = name.find(',', epsg);
  if (end == std::string::npos) end = name.size();
  const std::size_t last_colon = name.rfind(':', end - 1);
  if (last_colon != std::string::npos && last_colon > epsg) digits = last_colon + 1;
  return "EPSG:" + name.substr(digits, end - digits);
}

}  // namespace

bool is_city_gml(const std::string& text) { return input_format(text) == InputFormat::city_gml; }

CityModel read_city_gml(const std::string& path, const std::string& text,
                        const CityModelOptions& options, std::vector<std::string>& warnings) {
  // Step 1: well-formed XML, else the error at its line and column (pugixml); the parsed
  // document also gives the LoD0 geometry libcitygml does not read.
  const XmlFile document(path, text);

  // Step 2: libcitygml's model (no tessellation: urbanray cleans the polygons itself).
  citygml::ParserParams params;
  params.tesselate = false;
  params.keepVertices = false;
  auto logger = std::make_shared<CollectingLogger>();
  std::istringstream stream(text);
  std::shared_ptr<const citygml::CityModel> city;
  try {
    city = citygml::load(stream, params, logger);
  } catch (const std::exception& error) {
    throw InputError(FileLocation{path, 1, 1}, std::string("CityGML: ") + error.what());
  }
  if (!city) {
    throw InputError(FileLocation{path, 1, 1},
                     "libcitygml cannot read the CityGML model: " + logger->errors());
  }

  CityModel model;
  model.path = path;
  model.lod = options.lod;
  model.crs = crs_of(text);
  Reader reader(options, model);
  for (unsigned i = 0; i < city->getNumRootCityObjects(); ++i) {
    reader.read(city->getRootCityObject(i), "");
  }
  reader.read_lod0(document.document());
  reader.finish(path, warnings);
  for (std::string& warning : repair_warnings(model)) warnings.push_back(std::move(warning));
  return model;
}

}  // namespace urbanray::scene
