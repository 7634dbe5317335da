// A city model as its importer reads it (cityjson_reader.h): buildings as hulls of planar
// polygons in the model's own coordinates, before the scene builder places them in the
// scene's local frame. Every city format (CityJSON, CityGML, OBJ, rasters) reads into this.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/planar_region.h"
#include "core/vec.h"
#include "scene/scene.h"

namespace urbanray::scene {

struct ModelBuilding {
  BuildingAttributes attributes;  // attributes.source_id: the object's id in the model
  // The id of the building it is a part of (a CityJSON BuildingPart's parent); empty for a
  // whole building. Parts of one building move together when set on the ground.
  std::string parent_id;
  std::vector<HullPolygon> hull;  // cleaned (city_hull.h), in the model's coordinates
};

// What the import repaired or left out, counted over the model; the ids are the first few
// objects of each kind of case, for the warning that names them.
struct CityRepairs {
  std::size_t degenerate_polygons = 0;    // fewer than 3 distinct points, or no area: dropped
  std::size_t projected_polygons = 0;     // off their plane by less than the tolerance: flattened
  std::size_t triangulated_polygons = 0;  // farther off their plane: cut into triangles
  std::size_t repaired_polygons = 0;      // self-touching or self-crossing: made valid
  std::size_t merged_polygons = 0;        // coplanar neighbours merged into one face
  std::size_t reversed_solids = 0;        // solids whose polygons faced inwards: turned
  std::size_t skipped_objects = 0;        // buildings without geometry at the chosen LoD
  std::vector<std::string> degenerate_ids, triangulated_ids, repaired_ids, reversed_ids,
      skipped_ids;
};

// The city objects that cover the ground rather than stand on it, as CityJSON names them.
enum class GroundCoverType : std::uint8_t {
  road,              // Road
  railway,           // Railway
  transport_square,  // TransportSquare
  land_use,          // LandUse
  plant_cover,       // PlantCover
  water_body,        // WaterBody
};
// Its CityJSON type name ("Road"), and the type of a name (none for other objects).
std::string_view ground_cover_type_name(GroundCoverType type);
std::optional<GroundCoverType> ground_cover_type(std::string_view name);
std::vector<std::string> ground_cover_type_names();  // in the order of the enum

// A ground cover: what the object covers seen from above, relative to reference_m, as the
// valid polygons of its surfaces (they may overlap each other).
struct GroundCover {
  GroundCoverType type = GroundCoverType::road;
  std::string source_id;
  std::vector<PolygonWithHoles> polygons_m;
};

struct CityModel {
  std::string path;
  std::string crs;  // "EPSG:7415"; empty when the model names none
  std::string lod;  // the LoD chosen ("2.2"), or the highest of each building when empty
  // The hulls' points are relative to this point of the model's coordinates (CityJSON's
  // transform.translate), so that they keep their precision while they are cleaned.
  Vec3 reference_m;
  std::vector<ModelBuilding> buildings;
  // The triangles of its TIN relief (CityJSON TINRelief), relative to reference_m as the
  // hulls are, and the id of the relief object; empty when it has none.
  std::vector<std::array<Vec3, 3>> relief_triangles;
  std::string relief_id;
  std::vector<GroundCover> ground_covers;  // in model order
  CityRepairs repairs;
};

// The warning for the object types a reader skipped, by type with counts ("3 Bridge, 143
// Road"); empty when none was.
std::vector<std::string> not_imported_warnings(const std::string& path,
                                               const std::map<std::string, std::size_t>& counts);

// Warnings that say what was repaired (one line per kind of repair, with counts and up to
// five ids), prefixed by the model's path.
std::vector<std::string> repair_warnings(const CityModel& model);

}  // namespace urbanray::scene
