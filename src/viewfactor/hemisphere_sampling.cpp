#include "viewfactor/hemisphere_sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace urbanray::viewfactor {
namespace {

// Shirley & Chiu (1997), "A low distortion map between disk and square" (PBRT 3rd ed.,
// 13.6.2, ConcentricSampleDisk): area-preserving, so uniform in, uniform out.
Vec2 concentric_disk(double u1, double u2) {
  const double a = 2.0 * u1 - 1.0;
  const double b = 2.0 * u2 - 1.0;
  if (a == 0.0 && b == 0.0) return {0.0, 0.0};
  constexpr double quarter_pi = std::numbers::pi / 4.0;
  if (std::abs(a) > std::abs(b)) {
    const double theta = quarter_pi * (b / a);
    return {a * std::cos(theta), a * std::sin(theta)};
  }
  const double theta = 2.0 * quarter_pi - quarter_pi * (a / b);
  return {b * std::cos(theta), b * std::sin(theta)};
}

}  // namespace

Vec3 cosine_hemisphere_direction(double u1, double u2, const Vec3& tangent,
                                 const Vec3& bitangent, const Vec3& normal) {
  const Vec2 d = concentric_disk(u1, u2);
  const double z = std::sqrt(std::max(0.0, 1.0 - d.x * d.x - d.y * d.y));
  return tangent * d.x + bitangent * d.y + normal * z;
}

Vec3 stratified_cosine_direction(int index, int count, RandomStream& rng, const Vec3& tangent,
                                 const Vec3& bitangent, const Vec3& normal) {
  const int s = static_cast<int>(std::sqrt(static_cast<double>(count)));
  double u1 = rng.uniform();
  double u2 = rng.uniform();
  if (index < s * s) {
    const double inv_s = 1.0 / static_cast<double>(s);
    u1 = (static_cast<double>(index % s) + u1) * inv_s;
    u2 = (static_cast<double>(index / s) + u2) * inv_s;
  }
  return cosine_hemisphere_direction(u1, u2, tangent, bitangent, normal);
}

}  // namespace urbanray::viewfactor
