// The view-factor model's entry point: sample points on every patch, M cosine-weighted
// hemisphere rays from each, traced through the RayTracer interface, and from the very same
// rays the sky view factor, the Tregenza sky bins and the sparse element-to-element factors.
// Chunks of whole elements (~8k rays) are generated, traced and reduced in parallel, each on
// one core from start to end, and appended in element order. Closure holds per element by
// construction: every ray lands in exactly one of sky, an element, or beyond the domain, so
//   sky_view_factor + sum_j F_ij + beyond_domain_fraction = 1
// up to floating-point rounding.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/physics_settings.h"
#include "mesh/element.h"
#include "mesh/mesh.h"
#include "rt/ray_tracer.h"
#include "viewfactor/element_factors.h"
#include "viewfactor/sample_points.h"
#include "viewfactor/sky_view.h"

namespace urbanray::viewfactor {

// The sampling; the defaults are the run's (core/physics_settings.h).
struct ViewFactorSettings {
  int sample_grid_n = kDefaultPhysics.sample_grid_n;    // N x N sample points per patch
  int rays_per_point = kDefaultPhysics.rays_per_point;  // M hemisphere rays per sample point
  std::size_t rays_per_batch = 65536;  // at most this many rays per ray-tracer call
  BelowHorizonMiss below_horizon_miss = kDefaultPhysics.below_horizon;
};

// The sampling a run's physics settings ask for.
ViewFactorSettings view_factor_settings(const PhysicsSettings& physics);

struct ViewFactors {
  SamplePoints samples;
  SkyView sky;
  ElementFactors factors;
  std::uint64_t rays_traced = 0;
};

// Deterministic: the same inputs and seed give bit-identical results for any thread count
// (one random stream per sample point; accumulation in point order).
ViewFactors compute_view_factors(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                 const rt::RayTracer& tracer, const ViewFactorSettings& settings,
                                 std::uint64_t seed);

// How far ray origins are lifted off their surface along its normal, so a ray cannot hit the
// surface it starts on through float rounding: 1e-4 m plus a few float ulps of the coordinate.
double ray_origin_offset_m(const Vec3& position_m);

}  // namespace urbanray::viewfactor
