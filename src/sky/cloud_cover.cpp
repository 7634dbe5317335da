#include "sky/cloud_cover.h"

#include <algorithm>

namespace urbanray::sky {

double cloud_fraction_from_clearness(double ghi_W_m2, double clear_sky_ghi_W_m2) {
  if (!(clear_sky_ghi_W_m2 > 0.0)) return 0.0;
  return std::clamp(1.0 - ghi_W_m2 / clear_sky_ghi_W_m2, 0.0, 1.0);
}

std::vector<CloudEstimate> cloud_cover(std::span<const StepCloud> steps) {
  std::vector<CloudEstimate> estimates(steps.size());
  std::optional<double> last;
  std::optional<std::size_t> first_estimate;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const StepCloud& step = steps[i];
    if (step.from_weather) {
      estimates[i] = {std::clamp(*step.from_weather, 0.0, 1.0), CloudSource::weather};
      last = estimates[i].fraction;
    } else if (step.sun_elevation_deg >= kClearnessMinSunElevation_deg) {
      estimates[i] = {cloud_fraction_from_clearness(step.ghi_W_m2, step.clear_sky_ghi_W_m2),
                      CloudSource::clearness};
      last = estimates[i].fraction;
    } else if (last) {
      estimates[i] = {*last, CloudSource::carried};
      continue;
    } else {
      continue;  // before any estimate: filled below from the first one
    }
    if (!first_estimate) first_estimate = i;
  }
  if (first_estimate) {
    for (std::size_t i = 0; i < *first_estimate; ++i) {
      estimates[i] = {estimates[*first_estimate].fraction, CloudSource::carried};
    }
  }
  return estimates;
}

}  // namespace urbanray::sky
