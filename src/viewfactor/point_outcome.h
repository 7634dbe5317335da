// What the M hemisphere rays of one sample point found: the input of the sky-view and
// element-factor accumulators, so both are estimated from the very same rays.
#pragma once

#include <cstdint>
#include <vector>

namespace urbanray::viewfactor {

struct PointOutcome {
  std::uint32_t element_id = 0;
  int ray_count = 0;                        // M
  int sky_rays = 0;                         // escaped the scene
  int beyond_domain_rays = 0;               // missed everything below the horizon
  std::vector<std::uint32_t> sky_bins;      // Tregenza patch of each escaping ray above the horizon
  std::vector<std::uint32_t> hit_elements;  // element hit by each ray that hit a surface

  void clear(std::uint32_t element, int rays) {
    element_id = element;
    ray_count = rays;
    sky_rays = 0;
    beyond_domain_rays = 0;
    sky_bins.clear();
    hit_elements.clear();
  }
};

}  // namespace urbanray::viewfactor
