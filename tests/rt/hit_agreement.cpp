#include "hit_agreement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "backend_test.h"
#include "rt/brute_force_ray_tracer.h"
#include "test_mesh.h"

namespace urbanray::rt::testing {
namespace {

constexpr std::size_t kMaxDetails = 10;
constexpr double kLongestRay = 1e6;

// Closest points of segments p1-q1 and p2-q2: Ericson, Real-Time Collision Detection
// (2005), section 5.1.9, ClosestPtSegmentSegment. Returns their distance.
double segment_segment_distance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  const Vec3 d1 = q1 - p1;
  const Vec3 d2 = q2 - p2;
  const Vec3 r = p1 - p2;
  const double a = dot(d1, d1);
  const double e = dot(d2, d2);
  const double f = dot(d2, r);
  double s = 0.0;
  double t = 0.0;
  if (a <= 0.0 && e <= 0.0) return length(p1 - p2);
  if (a <= 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2);
      const double denominator = a * e - b * b;
      s = denominator != 0.0 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return length((p1 + d1 * s) - (p2 + d2 * t));
}

double magnitude(const Vec3& p) { return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); }

bool at_edge(const mesh::Mesh& mesh, const Ray& ray, std::uint32_t primitive_id) {
  const std::array<Vec3, 4> corners = primitive_corners(mesh, primitive_id);
  double scale = 1.0;
  for (const Vec3& corner : corners) scale = std::max(scale, magnitude(corner));
  return distance_to_primitive_edges(mesh, ray, primitive_id) <= kEdgeTolerance * scale;
}

bool grazing(const mesh::Mesh& mesh, const Ray& ray, std::uint32_t primitive_id) {
  const std::array<Vec3, 4> c = primitive_corners(mesh, primitive_id);
  const Vec3 normal = cross(c[1] - c[0], c[2] - c[0]);
  const Vec3 direction = to_double(ray.direction);
  return std::abs(dot(normal, direction)) < kGrazingCosine * length(normal) * length(direction);
}

bool at_interval_end(const Ray& ray, const Hit& hit) {
  return hit.hit() && (same_distance(hit.distance, ray.t_min) ||
                       (std::isfinite(ray.t_max) && same_distance(hit.distance, ray.t_max)));
}

}  // namespace

bool same_distance(double a, double b) {
  return std::abs(a - b) <= kDistanceTolerance * std::max({1.0, std::abs(a), std::abs(b)});
}

double distance_to_primitive_edges(const mesh::Mesh& mesh, const Ray& ray,
                                   std::uint32_t primitive_id) {
  const std::array<Vec3, 4> c = primitive_corners(mesh, primitive_id);
  const Vec3 origin = to_double(ray.origin);
  const Vec3 direction = to_double(ray.direction);
  const double t_end = std::min(static_cast<double>(ray.t_max), kLongestRay);
  const Vec3 start = origin + direction * static_cast<double>(ray.t_min);
  const Vec3 end = origin + direction * t_end;
  const std::array<std::array<int, 2>, 5> edges = {{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {1, 3}}};
  double distance = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : edges) {
    distance = std::min(distance, segment_segment_distance(start, end, c[a], c[b]));
  }
  return distance;
}

Agreement compare_hit(const mesh::Mesh& mesh, const Ray& ray, const Hit& reference,
                      const Hit& tested) {
  if (!reference.hit() && !tested.hit()) return Agreement::same;
  if (reference.hit() && tested.hit() && same_distance(reference.distance, tested.distance)) {
    return reference.patch_id == tested.patch_id ? Agreement::same : Agreement::tie_equal_distance;
  }
  for (const Hit* hit : {&reference, &tested}) {
    if (hit->hit() && at_edge(mesh, ray, hit->primitive_id)) return Agreement::tie_edge;
  }
  for (const Hit* hit : {&reference, &tested}) {
    if (hit->hit() && grazing(mesh, ray, hit->primitive_id)) return Agreement::tie_grazing;
  }
  if (at_interval_end(ray, reference) || at_interval_end(ray, tested)) {
    return Agreement::tie_interval_end;
  }
  return Agreement::mismatch;
}

AgreementReport compare_hits(const mesh::Mesh& mesh, std::span<const Ray> rays,
                             std::span<const Hit> reference, std::span<const Hit> tested) {
  AgreementReport report;
  report.rays = rays.size();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Agreement agreement = compare_hit(mesh, rays[i], reference[i], tested[i]);
    ++report.by_kind[static_cast<std::size_t>(agreement)];
    if (agreement == Agreement::same) {
      ++report.same;
    } else if (agreement == Agreement::mismatch) {
      ++report.mismatches;
      if (report.mismatch_details.size() < kMaxDetails) {
        report.mismatch_details.push_back("ray " + std::to_string(i) + ": reference " +
                                          describe(rays[i], reference[i]) + ", tested " +
                                          describe(rays[i], tested[i]));
      }
    } else {
      ++report.ties;
    }
  }
  return report;
}

std::string summary(const AgreementReport& report) {
  const auto count = [&](Agreement kind) {
    return std::to_string(report.by_kind[static_cast<std::size_t>(kind)]);
  };
  return std::to_string(report.rays) + " rays: " + std::to_string(report.same) + " same, " +
         std::to_string(report.ties) + " ties (" + count(Agreement::tie_equal_distance) +
         " equal distance, " + count(Agreement::tie_edge) + " edge, " +
         count(Agreement::tie_grazing) + " grazing, " + count(Agreement::tie_interval_end) +
         " interval end), " + std::to_string(report.mismatches) + " mismatches";
}

AgreementReport expect_agreement(const RayTracer& tracer, const mesh::Mesh& mesh,
                                 const std::vector<Ray>& rays, Coherence coherence) {
  const BruteForceRayTracer reference(mesh);
  const std::vector<Hit> expected = intersect_all(reference, rays);
  const std::vector<Hit> hits = intersect_all(tracer, rays, coherence);
  const std::vector<std::uint8_t> occluded = occluded_all(tracer, rays, coherence);
  const std::vector<std::uint8_t> expected_occluded = occluded_all(reference, rays);

  const AgreementReport report = compare_hits(mesh, rays, expected, hits);
  EXPECT_EQ(report.mismatches, 0u) << summary(report);
  for (const std::string& detail : report.mismatch_details) ADD_FAILURE() << detail;
  EXPECT_LE(static_cast<double>(report.ties), kMaxTieFraction * static_cast<double>(rays.size()))
      << summary(report);

  std::size_t occlusion_differences = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    // Occlusion tests the same primitives as the closest-hit query, so it must agree with it.
    EXPECT_EQ(occluded[i], hits[i].hit() ? 1 : 0)
        << "ray " << i << ": " << describe(rays[i], hits[i]);
    EXPECT_EQ(expected_occluded[i], expected[i].hit() ? 1 : 0) << "ray " << i;
    if (occluded[i] != expected_occluded[i]) {
      ++occlusion_differences;
      EXPECT_NE(compare_hit(mesh, rays[i], expected[i], hits[i]), Agreement::same) << "ray " << i;
    }
  }
  EXPECT_LE(occlusion_differences, report.ties);
  std::cout << "[ " << tracer.backend_name() << " ] " << summary(report) << "\n";
  return report;
}

std::string describe(const Ray& ray, const Hit& hit) {
  std::ostringstream text;
  text.precision(9);
  text << "{origin (" << ray.origin.x << ", " << ray.origin.y << ", " << ray.origin.z
       << ") direction (" << ray.direction.x << ", " << ray.direction.y << ", " << ray.direction.z
       << ") t [" << ray.t_min << ", " << ray.t_max << "]: ";
  if (hit.hit()) {
    text << "patch " << hit.patch_id << " primitive " << hit.primitive_id << " at " << hit.distance
         << (hit.front ? " front" : " back") << "}";
  } else {
    text << "miss}";
  }
  return text.str();
}

}  // namespace urbanray::rt::testing
