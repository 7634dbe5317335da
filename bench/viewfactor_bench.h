// View-factor sampling measured against raw Embree on the very rays it traces: the settings
// of the benchmark, and those rays, recorded once per city.
#pragma once

#include <cstddef>
#include <vector>

#include "rt/ray.h"
#include "viewfactor/view_factors.h"

namespace urbanray::bench {

// One sample point per patch and 16 hemisphere rays per point: ~0.6M rays for 4 boxes, ~10M
// for 1,000, enough to time and few enough to repeat.
viewfactor::ViewFactorSettings bench_view_factor_settings();

// Every ray compute_view_factors traces on bench_city(building_count) with those settings.
const std::vector<rt::Ray>& view_factor_rays(std::size_t building_count);

}  // namespace urbanray::bench
