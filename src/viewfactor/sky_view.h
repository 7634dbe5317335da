// Sky view factor per element: the fraction of cosine-weighted hemisphere rays from its sample
// points that escape the scene, with its standard error (point_estimator.h), the fraction that
// left the domain sideways below the horizon (counted as ground beyond the domain by default),
// and the escaping rays binned into the 145 Tregenza sky patches for the Perez sky.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "viewfactor/point_estimator.h"
#include "viewfactor/point_outcome.h"
#include "viewfactor/tregenza_bin.h"

namespace urbanray::viewfactor {

struct SkyView {
  std::vector<double> sky_view_factor;       // per element
  std::vector<double> sky_view_stderr;
  std::vector<double> beyond_domain_fraction;  // rays lost sideways below the horizon
  std::vector<double> beyond_domain_stderr;
  // Dense, element-major: weight of Tregenza patch k for element e at [e * 145 + k], the share
  // of the element's rays escaping through that patch; they sum to the sky view factor less
  // any below-horizon misses counted as sky.
  std::vector<float> sky_patch_weights;

  std::span<const float> patch_weights(std::uint32_t element) const {
    return std::span<const float>(sky_patch_weights)
        .subspan(static_cast<std::size_t>(element) * kTregenzaPatchCount, kTregenzaPatchCount);
  }
};

class SkyViewAccumulator {
 public:
  explicit SkyViewAccumulator(std::vector<std::uint32_t> points_per_element, int rays_per_point);
  void add(const PointOutcome& outcome);
  SkyView finish() const;

 private:
  std::vector<std::uint32_t> points_per_element_;
  int rays_per_point_;
  std::vector<PointSums> sky_;
  std::vector<PointSums> beyond_;
  std::vector<double> bins_;  // accumulated in double, stored as float
};

}  // namespace urbanray::viewfactor
