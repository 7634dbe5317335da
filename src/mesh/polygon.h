// Small planar-polygon helpers shared by the face builder and the patcher: signed area,
// Newell normals, and the fixed-capacity convex polygons patches are cut into.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "core/vec.h"

namespace urbanray::mesh {

// Signed area of a closed ring (no repeated closing point): positive when counter-clockwise.
// The shoelace formula (Gauss's area formula), evaluated relative to the first vertex so that
// rings far from the origin keep their precision.
double signed_area(std::span<const Vec2> ring);

// Newell's method for the normal of a (possibly slightly non-planar) polygon: the result
// points to the side from which the vertices appear counter-clockwise and its length is twice
// the polygon's area. Source: M. E. Newell, via I. E. Sutherland, R. F. Sproull and
// R. A. Schumacker, "A Characterization of Ten Hidden-Surface Algorithms" (1974), and
// F. Tampieri, "Newell's Method for Computing the Plane Equation of a Polygon", Graphics
// Gems III (1992). Evaluated relative to the first vertex, as signed_area is.
Vec3 newell_normal(std::span<const Vec3> polygon);

// A convex polygon in face coordinates, counter-clockwise, with at most kCapacity vertices
// (a trapezoid clipped to a band of rows has at most 6).
struct ConvexPolygon {
  static constexpr std::size_t kCapacity = 8;
  std::array<Vec2, kCapacity> vertices{};
  std::uint8_t size = 0;

  void push_back(Vec2 p);
  std::span<const Vec2> view() const { return {vertices.data(), size}; }
};

// Area and centroid of a simple polygon by the shoelace formula and its first moments
// (P. Bourke, "Calculating the area and centroid of a polygon", 1988), evaluated relative to
// `reference` (a nearby point, e.g. the patch cell's corner) to keep precision.
struct AreaCentroid {
  double area_m2 = 0.0;  // signed: positive for counter-clockwise polygons
  Vec2 centroid;         // meaningless when area_m2 == 0
};
AreaCentroid area_and_centroid(std::span<const Vec2> polygon, Vec2 reference);

}  // namespace urbanray::mesh
