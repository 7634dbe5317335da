// QUIC's building file QU_buildings.inp (QUIC 5.92, 6.01 and 6.1 share one layout), read into
// plain records. Each value sits on its own line, a number followed by an optional
// "!comment"; buildings are framed by "!Start Building N" / "!End Building N". The layout, as
// QUIC writes it and as QES reads it (QESCore's quBuildings::readQUICFile):
//
//   !QUIC 6.1
//   0.1   !Wall roughness length (m)
//   2     !Number of Buildings
//   5     !Number of Polygon Building Nodes   (all nodes of all polygon buildings)
//   !Start Building 1
//   1     !Group ID
//   1     !Geometry (1 rectangular, 2 elliptical, 6 polygon)
//   1     !Building Type (1 solid, 2 canopy: one more line, the attenuation coefficient)
//   12    !Height [m]            (above the base)
//   0     !Base Height (Zfo) [m]
//   702.5 !Centroid X [m]
//   665   !Centroid Y [m]
//   then for geometry 1 and 2: Xfo, Yfo, Length, Width, Rotation [deg];
//   for geometry 6: Number of Polygons, then per polygon "!Start Polygon k", Number of
//   Nodes, a "!X [m] Y [m]" comment, one "x y" line per node, "!End Polygon k"
//   !End Building 1
//
// Every error names the file, line and (where it helps) column.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_location.h"
#include "core/vec.h"

namespace urbanray::scene {

enum class QuicGeometry { rectangular = 1, elliptical = 2, polygon = 6 };

// One solid building as QUIC describes it. Canopies (building type 2) are not kept.
struct QuicBuilding {
  int id = 0;          // the N of "!Start Building N"
  FileLocation where;  // the "!Start Building N" line
  QuicGeometry geometry = QuicGeometry::rectangular;
  double height_m = 0;       // above the base, > 0
  double base_height_m = 0;  // QUIC's zfo, >= 0
  // Rectangular and elliptical buildings: (xfo, yfo) is the midpoint of the front (-x) face
  // before rotation; length along x and width along y before rotation; rotation
  // counter-clockwise in degrees about (xfo, yfo).
  double xfo_m = 0, yfo_m = 0, length_m = 0, width_m = 0, rotation_deg = 0;
  // Polygon buildings: the nodes of polygon 1 as written (the closing node often repeated).
  std::vector<Vec2> nodes_m;
  FileLocation nodes_where;  // the "!Start Polygon 1" line
};

struct QuicBuildingsFile {
  std::string path;
  std::string version;  // "5.92", "6.01" or "6.1"
  double wall_roughness_m = 0;
  std::vector<QuicBuilding> buildings;  // solid buildings, in file order
  int canopies_skipped = 0;             // building type 2 (vegetation), not solid
};

// The QUIC versions whose QU_buildings.inp layout this reader knows.
inline constexpr std::string_view kSupportedQuicVersions = "5.92, 6.01, 6.1";

// Throws InputError naming path:line:column on any deviation from the layout above.
QuicBuildingsFile read_quic_buildings(const std::filesystem::path& path);
// The same, from text already in memory; `path` names it in errors.
QuicBuildingsFile parse_quic_buildings(const std::string& path, std::string_view text);

// A rectangular or elliptical QUIC building as a scene box: the corner the box is rotated
// about, (xfo, yfo) - width/2 * e_W with e_W = (-sin r, cos r) (its south-west corner when
// r = 0). Length, width and rotation carry over unchanged.
Vec2 quic_box_corner(const QuicBuilding& building);

}  // namespace urbanray::scene
