// Regions of the plane made of polygons with holes, and the boolean operations on them that
// city models need: merging coplanar pieces of a triangulated roof into one face, cutting the
// shared part out of two touching walls, repairing a self-touching outline. The arithmetic is
// GEOS's (the geometry engine of PostGIS and GDAL), snapped to a fixed grid so that points
// meant to coincide do.
#pragma once

#include <array>
#include <vector>

#include "core/vec.h"

namespace urbanray {

// One polygon: an outer ring and the holes inside it. Rings have no repeated closing point;
// regions made here have counter-clockwise outer rings and clockwise holes.
struct PolygonWithHoles {
  std::vector<Vec2> outer;
  std::vector<std::vector<Vec2>> holes;
};

// A region: polygons whose interiors do not overlap (as GEOS returns them).
using PlanarRegion = std::vector<PolygonWithHoles>;

// The operations snap every result vertex to a grid of `grid_m` (GEOS's fixed precision
// model, GEOS >= 3.9 "OverlayNG"), so an edge shared by two inputs up to rounding is shared
// exactly. Inputs far from the origin lose precision: pass coordinates near it.
inline constexpr double kRegionGrid_m = 1e-6;

double region_area_m2(const PlanarRegion& region);

// The union of any polygons (they may overlap or merely touch along edges).
PlanarRegion region_union(const PlanarRegion& polygons, double grid_m = kRegionGrid_m);
PlanarRegion region_intersection(const PlanarRegion& a, const PlanarRegion& b,
                                 double grid_m = kRegionGrid_m);
PlanarRegion region_difference(const PlanarRegion& a, const PlanarRegion& b,
                               double grid_m = kRegionGrid_m);

// Whether the polygon is valid in the OGC Simple Features sense (rings simple, holes inside
// the outer ring and not overlapping each other, non-zero area).
bool is_valid_polygon(const PolygonWithHoles& polygon);

// The polygon made valid: a ring that crosses itself becomes the pieces it encloses (GEOS
// MakeValid, "linework" method: the same area a reader sees by even-odd), zero-area spikes
// and repeated points dropped. Empty when nothing with area is left.
PlanarRegion made_valid(const PolygonWithHoles& polygon, double grid_m = kRegionGrid_m);

// The polygon cut into triangles, counter-clockwise, using only its own vertices: the
// constrained Delaunay triangulation (GEOS >= 3.10), which among all triangulations
// maximises the smallest angle, so the cut does not depend on where the rings start.
std::vector<std::array<Vec2, 3>> triangulated(const PolygonWithHoles& polygon);

}  // namespace urbanray
