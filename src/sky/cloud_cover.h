// Cloud cover for the sky's longwave when the weather gives neither the downwelling longwave
// nor the cloud cover: estimated by day from how much of the clear-sky shortwave arrives
// (Crawford & Duchon 1999) and carried through the night.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace urbanray::sky {

// Crawford, T. M. & Duchon, C. E. (1999), "An improved parameterization for estimating
// effective atmospheric emissivity for use in calculating daytime downwelling longwave
// radiation", J. Appl. Meteor. 38, 474-480, eq. 13: the cloud fraction is 1 - s, s the ratio
// of the measured global irradiance to the clear-sky one (here Ineichen-Perez, sky/clear_sky.h,
// where they used Meyers & Dale 1983), clamped to [0, 1].
double cloud_fraction_from_clearness(double ghi_W_m2, double clear_sky_ghi_W_m2);

// Below this sun elevation the clearness says little (the clear-sky irradiance is small and
// its errors, and those of the pyranometer's cosine response, dominate the ratio): no
// estimate is made there, and the last one is carried on, as through the night.
inline constexpr double kClearnessMinSunElevation_deg = 10.0;

// Where each step's cloud fraction came from.
enum class CloudSource : std::uint8_t {
  weather,    // the file's cloud cover (EPW opaque sky cover, UMEP fcld)
  clearness,  // estimated from this step's shortwave
  carried,    // the nearest estimate before it (after it, before the first of the period)
  none,       // the period has no step with the sun high enough: clear (0)
};

struct StepCloud {
  std::optional<double> from_weather;  // the file's fraction 0..1, when it gives one
  double ghi_W_m2 = 0.0;
  double clear_sky_ghi_W_m2 = 0.0;
  double sun_elevation_deg = 0.0;
};

struct CloudEstimate {
  double fraction = 0.0;  // 0 clear .. 1 overcast
  CloudSource source = CloudSource::none;
};

// The cloud fraction of each step, in order: the file's where it has one; else from the
// clearness where the sun is at least kClearnessMinSunElevation_deg high; else carried from
// the last estimate before it (or, before the first, the first after it).
std::vector<CloudEstimate> cloud_cover(std::span<const StepCloud> steps);

}  // namespace urbanray::sky
