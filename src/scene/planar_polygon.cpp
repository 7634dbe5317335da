#include "scene/planar_polygon.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "core/number_format.h"
#include "scene/footprint.h"
#include "scene/number_parsing.h"

namespace urbanray::scene {
namespace {

// "0.204", "1.73e-06": distances in messages, to three significant digits.
std::string three_digits(double value) { return format_significant(value, 3); }

}  // namespace

Vec3 newell_normal(const std::vector<Vec3>& polygon) {
  Vec3 normal{0, 0, 0};
  if (polygon.empty()) return normal;
  // Taken about the first vertex (the sum does not change) so that large coordinates do not
  // cancel.
  const Vec3 origin = polygon.front();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec3 a = polygon[i] - origin;
    const Vec3 b = polygon[(i + 1) % polygon.size()] - origin;
    normal += Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  return normal;
}

std::vector<Vec3> validated_surface_polygon(const std::vector<Vec3>& points,
                                            const FileLocation& where, const std::string& context) {
  std::vector<Vec3> polygon = without_repeated_points(points);
  if (polygon.size() < 3) {
    throw InputError(where, context + ": a polygon needs at least 3 distinct points, got " +
                                std::to_string(polygon.size()));
  }
  // Step 1: size (bounding-box diagonal), area and normal.
  Vec3 low = polygon.front(), high = polygon.front();
  Vec3 centroid{0, 0, 0};
  for (const Vec3& p : polygon) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
    centroid += p;
  }
  centroid = centroid / static_cast<double>(polygon.size());
  const double size_m = length(high - low);

  // The point farthest from the first, and the one farthest from the line through both:
  // all points on one line when that distance vanishes.
  std::size_t far = 0;
  for (std::size_t i = 1; i < polygon.size(); ++i) {
    if (length(polygon[i] - polygon[0]) > length(polygon[far] - polygon[0])) far = i;
  }
  const Vec3 axis = polygon[far] - polygon[0];
  Vec3 widest_cross{0, 0, 0};
  for (const Vec3& p : polygon) {
    const Vec3 c = cross(axis, p - polygon[0]);
    if (length(c) > length(widest_cross)) widest_cross = c;
  }
  if (length(widest_cross) <= 1e-12 * dot(axis, axis)) {
    throw InputError(where, context + ": the polygon has zero area (its points lie on one line)");
  }
  const Vec3 twice_area_normal = newell_normal(polygon);
  const double area_m2 = 0.5 * length(twice_area_normal);
  // Newell's normal is the best-fit one; a polygon whose lobes cancel (a symmetric bow-tie)
  // has none, and takes the plane of its widest triangle instead, to be reported as crossing.
  const bool has_area = area_m2 > 1e-12 * size_m * size_m;
  const Vec3 normal = has_area ? twice_area_normal / (2.0 * area_m2) : normalize(widest_cross);

  // Step 2: planarity against the plane through the vertex mean.
  const double tolerance_m = 1e-6 * size_m;
  double worst_m = 0;
  std::size_t worst_index = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    // Of (nearly) equally distant vertices the first is named, whatever the rounding.
    const double distance_m = std::abs(dot(polygon[i] - centroid, normal));
    if (distance_m > worst_m * (1 + 1e-9)) {
      worst_m = distance_m;
      worst_index = i;
    }
  }
  if (worst_m > tolerance_m) {
    const Vec3& p = polygon[worst_index];
    throw InputError(where, context + ": the polygon is not planar: point " +
                                std::to_string(worst_index + 1) + " (" + format_number(p.x) + "," +
                                format_number(p.y) + "," + format_number(p.z) + ") lies " +
                                three_digits(worst_m) +
                                " m from the best-fit plane; expected at most " +
                                three_digits(tolerance_m) + " m (1e-6 of the polygon's size)");
  }
  // Step 3: simplicity, in a right-handed frame (u, v, normal) of the plane, in which the
  // polygon runs counter-clockwise.
  const Vec3 up{0, 0, 1};
  const Vec3 u = std::abs(normal.z) > 1.0 - 1e-12 ? Vec3{1, 0, 0} : normalize(cross(up, normal));
  const Vec3 v = cross(normal, u);
  std::vector<Vec2> projected;
  projected.reserve(polygon.size());
  for (const Vec3& p : polygon) projected.push_back({dot(p - centroid, u), dot(p - centroid, v)});
  if (const auto contact = find_edge_contact(projected)) {
    throw InputError(where, context + ": the polygon intersects itself: " +
                                describe_edge_contact(*contact, polygon) +
                                "; expected a simple polygon");
  }
  if (!has_area) throw InputError(where, context + ": the polygon has zero area");
  return polygon;
}

}  // namespace urbanray::scene
