#include "mesh/polygon.h"

#include "core/check.h"

namespace urbanray::mesh {

double signed_area(std::span<const Vec2> ring) {
  if (ring.size() < 3) return 0.0;
  const Vec2 origin = ring[0];
  double twice_area = 0.0;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
    twice_area += cross(ring[i] - origin, ring[i + 1] - origin);
  }
  return 0.5 * twice_area;
}

Vec3 newell_normal(std::span<const Vec3> polygon) {
  Vec3 normal{0.0, 0.0, 0.0};
  if (polygon.empty()) return normal;
  const Vec3 origin = polygon[0];
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec3 p = polygon[i] - origin;
    const Vec3 q = polygon[(i + 1) % polygon.size()] - origin;
    normal.x += (p.y - q.y) * (p.z + q.z);
    normal.y += (p.z - q.z) * (p.x + q.x);
    normal.z += (p.x - q.x) * (p.y + q.y);
  }
  return normal;
}

void ConvexPolygon::push_back(Vec2 p) {
  UR_CHECK_LT(size, kCapacity, "a clipped patch piece has at most 8 vertices");
  vertices[size++] = p;
}

AreaCentroid area_and_centroid(std::span<const Vec2> polygon, Vec2 reference) {
  double twice_area = 0.0;
  double moment_u = 0.0;
  double moment_v = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 p = polygon[i] - reference;
    const Vec2 q = polygon[(i + 1) % polygon.size()] - reference;
    const double c = cross(p, q);
    twice_area += c;
    moment_u += (p.x + q.x) * c;
    moment_v += (p.y + q.y) * c;
  }
  AreaCentroid result;
  result.area_m2 = 0.5 * twice_area;
  if (twice_area != 0.0) {
    result.centroid = reference + Vec2{moment_u, moment_v} * (1.0 / (3.0 * twice_area));
  } else {
    result.centroid = reference;
  }
  return result;
}

}  // namespace urbanray::mesh
