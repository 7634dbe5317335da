// Cosine-weighted hemisphere directions by Malley's method: uniform points on the unit disk
// (Shirley & Chiu's concentric mapping) projected up onto the hemisphere have density
// cos(theta) / pi (Pharr, Jakob & Humphreys, PBRT 3rd ed., 13.6.2-13.6.3). With that density
// the fraction of rays reaching a target is exactly its view factor from the point.
#pragma once

#include <cstdint>

#include "core/vec.h"
#include "viewfactor/random_stream.h"

namespace urbanray::viewfactor {

// (u1, u2) in [0, 1)^2 -> unit direction about the frame (tangent, bitangent, normal).
Vec3 cosine_hemisphere_direction(double u1, double u2, const Vec3& tangent,
                                 const Vec3& bitangent, const Vec3& normal);

// The i-th of `count` directions from one point: the first s*s (s = floor(sqrt(count))) are
// jittered in an s x s stratification of the unit square, the rest unstratified. Strata
// lower the variance below the binomial one without bias.
Vec3 stratified_cosine_direction(int index, int count, RandomStream& rng, const Vec3& tangent,
                                 const Vec3& bitangent, const Vec3& normal);

}  // namespace urbanray::viewfactor
