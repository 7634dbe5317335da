#include "rt/brute_force_ray_tracer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <optional>

#include "core/check.h"

namespace urbanray::rt {
namespace {

// Rays per task: enough work to amortise scheduling even for tiny meshes.
constexpr std::size_t kRaysPerTask = 16;

// Moller and Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", Journal of
// Graphics Tools 2(1), 1997: the ray parameter t where origin + t * direction meets the
// triangle (corner, corner + edge1, corner + edge2), or nothing. Edges and corners count as
// inside (u, v >= 0, u + v <= 1), so that a ray through the edge shared by two triangles
// hits at least one of them; a ray parallel to the triangle's plane misses.
std::optional<double> moller_trumbore(const Vec3& origin, const Vec3& direction, const Vec3& corner,
                                      const Vec3& edge1, const Vec3& edge2) {
  const Vec3 p = cross(direction, edge2);
  const double determinant = dot(edge1, p);
  if (determinant == 0.0) return std::nullopt;
  const double inverse_determinant = 1.0 / determinant;
  const Vec3 s = origin - corner;
  const double u = dot(s, p) * inverse_determinant;
  if (!(u >= 0.0 && u <= 1.0)) return std::nullopt;
  const Vec3 q = cross(s, edge1);
  const double v = dot(direction, q) * inverse_determinant;
  if (!(v >= 0.0 && u + v <= 1.0)) return std::nullopt;
  return dot(edge2, q) * inverse_determinant;
}

}  // namespace

BruteForceRayTracer::BruteForceRayTracer(const mesh::Mesh& mesh, PrimitiveSet set)
    : geometry_(mesh, set) {
  const std::span<const Vec3f> vertices = geometry_.vertices();
  const std::span<const std::array<std::uint32_t, 4>> primitives = geometry_.primitives();
  const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c,
                       std::uint32_t primitive_id) {
    const Vec3 corner = to_double(vertices[a]);
    triangles_.push_back(
        {corner, to_double(vertices[b]) - corner, to_double(vertices[c]) - corner, primitive_id});
  };
  triangles_.reserve(2 * primitives.size());
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const auto& [v0, v1, v2, v3] = primitives[i];
    const auto primitive_id = static_cast<std::uint32_t>(i);
    // Embree's split of a quad (rtcore docs, RTC_GEOMETRY_TYPE_QUAD): triangles (v0, v1, v3)
    // and (v2, v3, v1); a quad with v2 == v3 is the triangle (v0, v1, v2).
    if (v2 == v3) {
      add(v0, v1, v2, primitive_id);
    } else {
      add(v0, v1, v3, primitive_id);
      add(v2, v3, v1, primitive_id);
    }
  }
}

Hit BruteForceRayTracer::closest_hit(const Ray& ray) const {
  const Vec3 origin = to_double(ray.origin);
  const Vec3 direction = to_double(ray.direction);
  double best_t = 0.0;
  std::optional<std::uint32_t> best_primitive;
  for (const Triangle& triangle : triangles_) {
    const std::optional<double> t =
        moller_trumbore(origin, direction, triangle.corner, triangle.edge1, triangle.edge2);
    if (!t || !(*t >= ray.t_min && *t <= ray.t_max)) continue;
    // Triangles are in primitive order, so on an exact tie the first (smallest id) stays.
    if (!best_primitive || *t < best_t) {
      best_t = *t;
      best_primitive = triangle.primitive_id;
    }
  }
  if (!best_primitive) return Hit{};
  return geometry_.mapper().map(ray, *best_primitive, static_cast<float>(best_t));
}

bool BruteForceRayTracer::any_hit(const Ray& ray) const {
  const Vec3 origin = to_double(ray.origin);
  const Vec3 direction = to_double(ray.direction);
  for (const Triangle& triangle : triangles_) {
    const std::optional<double> t =
        moller_trumbore(origin, direction, triangle.corner, triangle.edge1, triangle.edge2);
    if (t && *t >= ray.t_min && *t <= ray.t_max) return true;
  }
  return false;
}

void BruteForceRayTracer::intersect(std::span<const Ray> rays, std::span<Hit> hits,
                                    Coherence /*coherence*/) const {
  UR_CHECK_EQ(hits.size(), rays.size(), "one hit per ray");
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), kRaysPerTask),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        hits[i] = closest_hit(rays[i]);
                      }
                    });
}

void BruteForceRayTracer::occluded(std::span<const Ray> rays, std::span<std::uint8_t> occluded,
                                   Coherence /*coherence*/) const {
  UR_CHECK_EQ(occluded.size(), rays.size(), "one result per ray");
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), kRaysPerTask),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        occluded[i] = any_hit(rays[i]) ? 1 : 0;
                      }
                    });
}

}  // namespace urbanray::rt
