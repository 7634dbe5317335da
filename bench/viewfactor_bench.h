// View-factor sampling measured against raw Embree on the very rays it traces: the settings
// of each benchmark, and those rays, recorded once per city and sampling.
#pragma once

#include <cstddef>
#include <vector>

#include <benchmark/benchmark.h>

#include "rt/ray.h"
#include "viewfactor/view_factors.h"

namespace urbanray::bench {

// A benchmark's sampling: N x N sample points per patch, M rays per point.
struct ViewFactorSampling {
  long building_count = 4;
  int sample_grid_n = 4;
  int rays_per_point = 64;
  auto operator<=>(const ViewFactorSampling&) const = default;
};

// The sampling of a view-factor benchmark from its arguments (buildings, grid, rays).
ViewFactorSampling view_factor_sampling_of(const benchmark::State& state);
viewfactor::ViewFactorSettings settings_of(const ViewFactorSampling& sampling);

// Every ray compute_view_factors traces on the sampling's city with its settings.
const std::vector<rt::Ray>& view_factor_rays(const ViewFactorSampling& sampling);

}  // namespace urbanray::bench
