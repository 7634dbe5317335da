// Comparing a backend's hits with the brute-force reference, ray by ray. Backends trace in
// different precisions (Embree in float, brute force in double), so they may disagree where
// the answer is a genuine floating-point tie; those disagreements are classified and
// counted, every other one is a mismatch.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rt/ray.h"
#include "rt/ray_tracer.h"

namespace urbanray::rt::testing {

// Distances agree when |a - b| <= kDistanceTolerance * max(1, |a|, |b|).
inline constexpr double kDistanceTolerance = 1e-4;
// A ray passes "at" an edge within kEdgeTolerance * max(1, the larger coordinate magnitude of
// the edge): the float rounding of the scene's coordinates.
inline constexpr double kEdgeTolerance = 1e-5;
// A ray grazes a primitive when |cos(angle to its normal)| is below this: float distances
// then lose about 1 / cos of their relative precision.
inline constexpr double kGrazingCosine = 1e-3;

enum class Agreement : std::uint8_t {
  same,                // both miss, or hit the same patch at the same distance
  tie_equal_distance,  // different patches at the same distance (coplanar or shared edges)
  tie_edge,            // the ray passes at an edge of a primitive either backend hit
  tie_grazing,         // the ray grazes a primitive either backend hit
  tie_interval_end,    // a hit at t_min or t_max
  mismatch,
};

struct AgreementReport {
  std::size_t rays = 0;
  std::size_t same = 0;
  std::size_t ties = 0;
  std::size_t mismatches = 0;
  std::array<std::size_t, 6> by_kind{};       // indexed by Agreement
  std::vector<std::string> mismatch_details;  // the first few, for the failure message
};

bool same_distance(double a, double b);

// How `tested` relates to `reference` for this ray.
Agreement compare_hit(const mesh::Mesh& mesh, const Ray& ray, const Hit& reference,
                      const Hit& tested);

AgreementReport compare_hits(const mesh::Mesh& mesh, std::span<const Ray> rays,
                             std::span<const Hit> reference, std::span<const Hit> tested);

// The shortest distance between the ray's segment [t_min, min(t_max, 1e6)] and the edges
// of primitive `primitive_id` (its outline and the diagonal v1-v3 Embree splits it along).
double distance_to_primitive_edges(const mesh::Mesh& mesh, const Ray& ray,
                                   std::uint32_t primitive_id);

// Ties must be rare: at most this fraction of the rays of a set.
inline constexpr double kMaxTieFraction = 0.005;

// GoogleTest expectations: traces rays with `tracer` and with brute force, and expects no
// mismatches, at most kMaxTieFraction ties, and occlusion equal to "the closest-hit query
// hit something" for both. Prints the summary and returns the report.
AgreementReport expect_agreement(const RayTracer& tracer, const mesh::Mesh& mesh,
                                 const std::vector<Ray>& rays,
                                 Coherence coherence = Coherence::incoherent);

std::string describe(const Ray& ray, const Hit& hit);
// "1000 rays: 990 same, 10 ties (2 equal distance, 8 edge, 0 grazing, 0 interval end), 0
// mismatches"
std::string summary(const AgreementReport& report);

}  // namespace urbanray::rt::testing
