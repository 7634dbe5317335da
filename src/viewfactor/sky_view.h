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

// One element's escaping rays by sky patch: the Tregenza patches they left through, in
// increasing order, and each one's weight (its share of the element's rays).
struct SkyPatchWeights {
  std::span<const std::uint8_t> patch;
  std::span<const float> weight;
};

struct SkyView {
  std::vector<double> sky_view_factor;  // per element
  std::vector<double> sky_view_stderr;
  std::vector<double> beyond_domain_fraction;  // rays lost sideways below the horizon
  std::vector<double> beyond_domain_stderr;
  // Sparse, element-major (compressed rows): element e's patches are entries
  // [patch_start[e], patch_start[e + 1]) of patch_id and patch_weight, only those its rays
  // escaped through (weight > 0), in increasing patch order. Each weight is the share of the
  // element's rays escaping through that patch; they sum to the sky view factor less any
  // below-horizon misses counted as sky. An element sees at most min(145, its ray count)
  // patches: 5 bytes an entry instead of a dense 580-byte row, which at the cheap samplings
  // of large cities (16 rays an element) was most of the view factors' memory and time.
  std::vector<std::uint32_t> patch_start{0};  // element count + 1
  std::vector<std::uint8_t> patch_id;
  std::vector<float> patch_weight;

  SkyPatchWeights patch_weights(std::uint32_t element) const {
    const std::size_t first = patch_start[element];
    const std::size_t count = patch_start[element + 1] - first;
    return {std::span<const std::uint8_t>(patch_id).subspan(first, count),
            std::span<const float>(patch_weight).subspan(first, count)};
  }
  // The dense row of 145 weights of one element (zero where its rays did not escape).
  std::vector<float> dense_patch_weights(std::uint32_t element) const;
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
