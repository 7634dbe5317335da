// Cosine-weighted hemisphere directions by Malley's method: uniform points on the unit disk
// (Shirley & Chiu's concentric mapping) projected up onto the hemisphere have density
// cos(theta) / pi (Pharr, Jakob & Humphreys, PBRT 3rd ed., 13.6.2-13.6.3). With that density
// the fraction of rays reaching a target is exactly its view factor from the point.
//
// Inline, because the view-factor sampling calls it once per ray: the loops over a point's
// rays (HemisphereStrata) give bit-for-bit the directions of stratified_cosine_direction.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/vec.h"
#include "viewfactor/random_stream.h"

namespace urbanray::viewfactor {

// Shirley & Chiu (1997), "A low distortion map between disk and square" (PBRT 3rd ed.,
// 13.6.2, ConcentricSampleDisk): area-preserving, so uniform in, uniform out. The two
// wedges differ only in which coordinate is the radius and in the angle's formula; choosing
// both by value instead of by branch spares a mispredicted jump per ray (the wedge is random).
inline Vec2 concentric_disk(double u1, double u2) {
  const double a = 2.0 * u1 - 1.0;
  const double b = 2.0 * u2 - 1.0;
  if (a == 0.0 && b == 0.0) return {0.0, 0.0};
  constexpr double quarter_pi = std::numbers::pi / 4.0;
  const bool a_wedge = std::abs(a) > std::abs(b);
  const double radius = a_wedge ? a : b;
  const double theta = a_wedge ? quarter_pi * (b / a) : 2.0 * quarter_pi - quarter_pi * (a / b);
  return {radius * std::cos(theta), radius * std::sin(theta)};
}

// (u1, u2) in [0, 1)^2 -> unit direction about the frame (tangent, bitangent, normal).
inline Vec3 cosine_hemisphere_direction(double u1, double u2, const Vec3& tangent,
                                        const Vec3& bitangent, const Vec3& normal) {
  const Vec2 d = concentric_disk(u1, u2);
  const double z = std::sqrt(std::max(0.0, 1.0 - d.x * d.x - d.y * d.y));
  return tangent * d.x + bitangent * d.y + normal * z;
}

// The `count` directions from one point: the first s*s (s = floor(sqrt(count))) are jittered
// in an s x s stratification of the unit square (index i in column i % s, row i / s), the
// rest unstratified. Strata lower the variance below the binomial one without bias.
class HemisphereStrata {
 public:
  explicit HemisphereStrata(int count)
      : count_(count),
        side_(static_cast<int>(std::sqrt(static_cast<double>(count)))),
        inv_side_(1.0 / static_cast<double>(side_)) {}

  // Direction `index`: two draws from rng, then the stratum's jitter.
  Vec3 direction(int index, RandomStream& rng, const Vec3& tangent, const Vec3& bitangent,
                 const Vec3& normal) const {
    double u1 = rng.uniform();
    double u2 = rng.uniform();
    if (index < side_ * side_) {
      u1 = (static_cast<double>(index % side_) + u1) * inv_side_;
      u2 = (static_cast<double>(index / side_) + u2) * inv_side_;
    }
    return cosine_hemisphere_direction(u1, u2, tangent, bitangent, normal);
  }

  // out(index, direction) for every index in order, as direction(index, ...) would give
  // them, without a division per ray to find the stratum.
  template <typename Out>
  void for_each_direction(RandomStream& rng, const Vec3& tangent, const Vec3& bitangent,
                          const Vec3& normal, Out&& out) const {
    int index = 0;
    for (int row = 0; row < side_; ++row) {
      for (int column = 0; column < side_; ++column, ++index) {
        const double u1 = rng.uniform();
        const double u2 = rng.uniform();
        out(index, cosine_hemisphere_direction((static_cast<double>(column) + u1) * inv_side_,
                                               (static_cast<double>(row) + u2) * inv_side_, tangent,
                                               bitangent, normal));
      }
    }
    for (; index < count_; ++index) {
      const double u1 = rng.uniform();
      const double u2 = rng.uniform();
      out(index, cosine_hemisphere_direction(u1, u2, tangent, bitangent, normal));
    }
  }

 private:
  int count_;
  int side_;
  double inv_side_;
};

// The i-th of `count` directions from one point (HemisphereStrata(count).direction).
inline Vec3 stratified_cosine_direction(int index, int count, RandomStream& rng,
                                        const Vec3& tangent, const Vec3& bitangent,
                                        const Vec3& normal) {
  return HemisphereStrata(count).direction(index, rng, tangent, bitangent, normal);
}

}  // namespace urbanray::viewfactor
