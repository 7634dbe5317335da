#include "core/planar_region.h"

#include <geos_c.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/check.h"

namespace urbanray {
namespace {

// One GEOS context per thread (the reentrant API), its last message kept for the exception
// a failed operation throws.
struct GeosContext {
  GEOSContextHandle_t handle = nullptr;
  std::string last_error;

  GeosContext() {
    handle = GEOS_init_r();
    GEOSContext_setErrorMessageHandler_r(
        handle,
        [](const char* message, void* user) {
          static_cast<GeosContext*>(user)->last_error = message != nullptr ? message : "";
        },
        this);
  }
  ~GeosContext() { GEOS_finish_r(handle); }
  GeosContext(const GeosContext&) = delete;
  GeosContext& operator=(const GeosContext&) = delete;
};

GeosContext& context() {
  thread_local GeosContext instance;
  return instance;
}

struct GeometryDeleter {
  void operator()(GEOSGeometry* geometry) const { GEOSGeom_destroy_r(context().handle, geometry); }
};
using Geometry = std::unique_ptr<GEOSGeometry, GeometryDeleter>;

Geometry checked(GEOSGeometry* geometry, const char* operation) {
  if (geometry == nullptr) {
    throw std::runtime_error(std::string("polygon ") + operation +
                             " failed: " + context().last_error);
  }
  return Geometry(geometry);
}

GEOSGeometry* make_ring(const std::vector<Vec2>& ring) {
  GEOSContextHandle_t h = context().handle;
  const auto n = static_cast<unsigned>(ring.size());
  GEOSCoordSequence* sequence = GEOSCoordSeq_create_r(h, n + 1, 2);
  for (unsigned i = 0; i <= n; ++i) {
    const Vec2& p = ring[i % n];
    GEOSCoordSeq_setXY_r(h, sequence, i, p.x, p.y);
  }
  return GEOSGeom_createLinearRing_r(h, sequence);
}

// A polygon with fewer than 3 points in a ring cannot be a GEOS ring: it has no area anyway.
bool has_ring_shape(const std::vector<Vec2>& ring) { return ring.size() >= 3; }

GEOSGeometry* make_polygon(const PolygonWithHoles& polygon) {
  GEOSContextHandle_t h = context().handle;
  std::vector<GEOSGeometry*> holes;
  for (const auto& hole : polygon.holes) {
    if (has_ring_shape(hole)) holes.push_back(make_ring(hole));
  }
  return GEOSGeom_createPolygon_r(h, make_ring(polygon.outer), holes.data(),
                                  static_cast<unsigned>(holes.size()));
}

Geometry make_region(const PlanarRegion& region) {
  GEOSContextHandle_t h = context().handle;
  std::vector<GEOSGeometry*> polygons;
  for (const PolygonWithHoles& polygon : region) {
    if (has_ring_shape(polygon.outer)) polygons.push_back(make_polygon(polygon));
  }
  return checked(GEOSGeom_createCollection_r(h, GEOS_MULTIPOLYGON, polygons.data(),
                                             static_cast<unsigned>(polygons.size())),
                 "construction");
}

std::vector<Vec2> ring_points(const GEOSGeometry* ring) {
  GEOSContextHandle_t h = context().handle;
  const GEOSCoordSequence* sequence = GEOSGeom_getCoordSeq_r(h, ring);
  unsigned size = 0;
  GEOSCoordSeq_getSize_r(h, sequence, &size);
  std::vector<Vec2> points;
  points.reserve(size);
  for (unsigned i = 0; i + 1 < size; ++i) {  // the last point repeats the first
    Vec2 p;
    GEOSCoordSeq_getXY_r(h, sequence, i, &p.x, &p.y);
    points.push_back(p);
  }
  return points;
}

double ring_signed_area(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
    twice += cross(ring[i] - ring[0], ring[i + 1] - ring[0]);
  }
  return 0.5 * twice;
}

void orient(std::vector<Vec2>& ring, bool counter_clockwise) {
  if ((ring_signed_area(ring) > 0.0) != counter_clockwise) {
    std::reverse(ring.begin(), ring.end());
  }
}

// Polygons of any geometry GEOS returns (polygon, multipolygon, collection with lines and
// points from a degenerate overlay: those have no area and are dropped).
void collect_polygons(const GEOSGeometry* geometry, PlanarRegion& out) {
  GEOSContextHandle_t h = context().handle;
  const int type = GEOSGeomTypeId_r(h, geometry);
  if (type == GEOS_POLYGON) {
    if (GEOSisEmpty_r(h, geometry) == 1) return;
    PolygonWithHoles polygon;
    polygon.outer = ring_points(GEOSGetExteriorRing_r(h, geometry));
    orient(polygon.outer, true);
    const int holes = GEOSGetNumInteriorRings_r(h, geometry);
    for (int i = 0; i < holes; ++i) {
      polygon.holes.push_back(ring_points(GEOSGetInteriorRingN_r(h, geometry, i)));
      orient(polygon.holes.back(), false);
    }
    if (polygon.outer.size() >= 3) out.push_back(std::move(polygon));
    return;
  }
  if (type == GEOS_MULTIPOLYGON || type == GEOS_GEOMETRYCOLLECTION) {
    const int parts = GEOSGetNumGeometries_r(h, geometry);
    for (int i = 0; i < parts; ++i) collect_polygons(GEOSGetGeometryN_r(h, geometry, i), out);
  }
}

PlanarRegion to_region(const Geometry& geometry) {
  PlanarRegion region;
  collect_polygons(geometry.get(), region);
  return region;
}

}  // namespace

double region_area_m2(const PlanarRegion& region) {
  double area = 0.0;
  for (const PolygonWithHoles& polygon : region) {
    area += std::abs(ring_signed_area(polygon.outer));
    for (const auto& hole : polygon.holes) area -= std::abs(ring_signed_area(hole));
  }
  return area;
}

PlanarRegion region_union(const PlanarRegion& polygons, double grid_m) {
  if (polygons.empty()) return {};
  const Geometry input = make_region(polygons);
  return to_region(checked(GEOSUnaryUnionPrec_r(context().handle, input.get(), grid_m), "union"));
}

PlanarRegion region_intersection(const PlanarRegion& a, const PlanarRegion& b, double grid_m) {
  if (a.empty() || b.empty()) return {};
  const Geometry ga = make_region(a);
  const Geometry gb = make_region(b);
  return to_region(checked(GEOSIntersectionPrec_r(context().handle, ga.get(), gb.get(), grid_m),
                           "intersection"));
}

PlanarRegion region_difference(const PlanarRegion& a, const PlanarRegion& b, double grid_m) {
  if (a.empty()) return {};
  if (b.empty()) return region_union(a, grid_m);
  const Geometry ga = make_region(a);
  const Geometry gb = make_region(b);
  return to_region(
      checked(GEOSDifferencePrec_r(context().handle, ga.get(), gb.get(), grid_m), "difference"));
}

bool is_valid_polygon(const PolygonWithHoles& polygon) {
  if (polygon.outer.size() < 3) return false;
  for (const auto& hole : polygon.holes) {
    if (hole.size() < 3) return false;
  }
  const Geometry geometry = checked(make_polygon(polygon), "construction");
  double area = 0.0;
  GEOSArea_r(context().handle, geometry.get(), &area);
  return GEOSisValid_r(context().handle, geometry.get()) == 1 && area > 0.0;
}

PlanarRegion made_valid(const PolygonWithHoles& polygon, double grid_m) {
  if (polygon.outer.size() < 3) return {};
  const Geometry geometry = checked(make_polygon(polygon), "construction");
  const Geometry valid = checked(GEOSMakeValid_r(context().handle, geometry.get()), "repair");
  // Snapping to the grid merges points that only rounding kept apart.
  return region_union(to_region(valid), grid_m);
}

std::vector<std::array<Vec2, 3>> triangulated(const PolygonWithHoles& polygon) {
  std::vector<std::array<Vec2, 3>> triangles;
  if (polygon.outer.size() < 3) return triangles;
  const Geometry geometry = checked(make_polygon(polygon), "construction");
  const Geometry result = checked(
      GEOSConstrainedDelaunayTriangulation_r(context().handle, geometry.get()), "triangulation");
  PlanarRegion pieces;
  collect_polygons(result.get(), pieces);
  for (const PolygonWithHoles& piece : pieces) {
    if (piece.outer.size() != 3) continue;  // GEOS returns triangles only
    triangles.push_back({piece.outer[0], piece.outer[1], piece.outer[2]});
  }
  return triangles;
}

}  // namespace urbanray
