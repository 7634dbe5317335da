// Degrees and radians, one header for both directions, named so that a factor's direction is
// in its name (a bare `kDeg` once meant pi/180 in one file and 180/pi in another).
//
// radians(x) and degrees(x) evaluate x * pi / 180 and x * 180 / pi as written, two roundings;
// the constants are the ratio rounded once, so x * kRadiansPerDegree can differ from
// radians(x) in the last bit. Each formula keeps the form it was validated with, so that its
// results stay bit for bit what they were.
#pragma once

#include <numbers>

namespace urbanray {

inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

constexpr double radians(double angle_deg) { return angle_deg * std::numbers::pi / 180.0; }
constexpr double degrees(double angle_rad) { return angle_rad * 180.0 / std::numbers::pi; }

}  // namespace urbanray
