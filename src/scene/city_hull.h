// Cleaning a city model's polygons into hull polygons urbanray can cut into patches: every
// polygon planar, simple and with area, and coplanar neighbours (a triangulated wall or roof)
// merged back into one face so that its patches are whole cells rather than slivers.
#pragma once

#include <string>
#include <vector>

#include "core/vec.h"
#include "scene/city_model.h"
#include "scene/scene.h"

namespace urbanray::scene {

// A polygon as the model gives it: rings of points (the first the outer ring, counter-
// clockwise seen from outside), a kind when the model says it.
struct RawPolygon {
  std::vector<std::vector<Vec3>> rings;
  std::optional<HullSurfaceKind> kind;  // none: classified by the normal
  std::string material_name;            // as the model names it (OBJ usemtl); may be empty
};

// Tolerances, in metres: points within kPlaneTolerance_m of a polygon's plane are moved onto
// it; a polygon with a point farther off is cut into triangles (constrained Delaunay, GEOS).
// Polygons merge when their normals agree within kMergeAngle_deg and their planes within
// kPlaneTolerance_m.
inline constexpr double kPlaneTolerance_m = 0.02;
inline constexpr double kMergeAngle_deg = 0.5;

// A polygon without semantics: a roof when its normal is within 80 degrees of up, a floor
// within 80 degrees of down, else a wall.
HullSurfaceKind kind_by_normal(const Vec3& unit_normal);

// The cleaned hull of one object (`id` names it in `repairs`). Coordinates should be near the
// origin (the caller subtracts a point of the model) so that rounding stays below microns.
std::vector<HullPolygon> cleaned_hull(const std::vector<RawPolygon>& polygons,
                                      const std::string& id, CityRepairs& repairs);

// Adds one object of a model: its polygons turned outwards when `closed` (a solid) and they
// enclose a negative volume, cleaned; counted as skipped (repairs) when nothing is left.
// attributes.source_id names it in the repairs.
void add_model_building(CityModel& model, BuildingAttributes attributes, std::string parent_id,
                        std::vector<RawPolygon> polygons, bool closed);

}  // namespace urbanray::scene
