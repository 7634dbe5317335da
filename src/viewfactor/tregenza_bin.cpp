#include "viewfactor/tregenza_bin.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace urbanray::viewfactor {

std::uint32_t tregenza_patch_of(const Vec3& direction) {
  static constexpr std::array<std::uint32_t, 8> kPerBand{30, 30, 24, 24, 18, 12, 6, 1};
  constexpr double kDeg = 180.0 / std::numbers::pi;
  const double altitude_deg = std::asin(std::clamp(direction.z, -1.0, 1.0)) * kDeg;
  const auto band = static_cast<std::size_t>(std::clamp(std::floor(altitude_deg / 12.0), 0.0, 7.0));
  std::uint32_t first = 0;
  for (std::size_t b = 0; b < band; ++b) first += kPerBand[b];
  const std::uint32_t count = kPerBand[band];
  if (count == 1) return first;
  // Azimuth clockwise from north in [0, 360).
  double azimuth_deg = std::atan2(direction.x, direction.y) * kDeg;
  if (azimuth_deg < 0.0) azimuth_deg += 360.0;
  const double width_deg = 360.0 / static_cast<double>(count);
  // Patch 0 spans [-width/2, width/2): shift by half a patch before dividing.
  const auto k = static_cast<std::uint32_t>(std::floor((azimuth_deg + 0.5 * width_deg) / width_deg));
  return first + k % count;
}

}  // namespace urbanray::viewfactor
