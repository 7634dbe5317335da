#include "viewfactor/sky_view.h"

#include <utility>

namespace urbanray::viewfactor {

std::vector<float> SkyView::dense_patch_weights(std::uint32_t element) const {
  std::vector<float> dense(kTregenzaPatchCount, 0.0f);
  const SkyPatchWeights weights = patch_weights(element);
  for (std::size_t k = 0; k < weights.patch.size(); ++k)
    dense[weights.patch[k]] = weights.weight[k];
  return dense;
}

SkyViewAccumulator::SkyViewAccumulator(std::vector<std::uint32_t> points_per_element,
                                       int rays_per_point)
    : points_per_element_(std::move(points_per_element)),
      rays_per_point_(rays_per_point),
      sky_(points_per_element_.size()),
      beyond_(points_per_element_.size()),
      bins_(points_per_element_.size() * kTregenzaPatchCount, 0.0) {}

void SkyViewAccumulator::add(const PointOutcome& outcome) {
  const double m = static_cast<double>(outcome.ray_count);
  sky_[outcome.element_id].add(static_cast<double>(outcome.sky_rays) / m);
  beyond_[outcome.element_id].add(static_cast<double>(outcome.beyond_domain_rays) / m);
  // Each ray carries 1 / (M n) of the element's sky view.
  const double weight = 1.0 / (m * static_cast<double>(points_per_element_[outcome.element_id]));
  double* bins = bins_.data() + static_cast<std::size_t>(outcome.element_id) * kTregenzaPatchCount;
  for (const std::uint32_t bin : outcome.sky_bins) bins[bin] += weight;
}

SkyView SkyViewAccumulator::finish() const {
  SkyView view;
  const std::size_t n = points_per_element_.size();
  view.sky_view_factor.resize(n);
  view.sky_view_stderr.resize(n);
  view.beyond_domain_fraction.resize(n);
  view.beyond_domain_stderr.resize(n);
  const double m = static_cast<double>(rays_per_point_);
  for (std::size_t e = 0; e < n; ++e) {
    const double points = static_cast<double>(points_per_element_[e]);
    const Estimate sky = estimate_from(sky_[e], points, m);
    const Estimate beyond = estimate_from(beyond_[e], points, m);
    view.sky_view_factor[e] = sky.mean;
    view.sky_view_stderr[e] = sky.stderr_;
    view.beyond_domain_fraction[e] = beyond.mean;
    view.beyond_domain_stderr[e] = beyond.stderr_;
  }
  view.patch_start.reserve(n + 1);
  for (std::size_t e = 0; e < n; ++e) {
    for (std::size_t k = 0; k < kTregenzaPatchCount; ++k) {
      const double w = bins_[e * kTregenzaPatchCount + k];
      if (w == 0.0) continue;
      view.patch_id.push_back(static_cast<std::uint8_t>(k));
      view.patch_weight.push_back(static_cast<float>(w));
    }
    view.patch_start.push_back(static_cast<std::uint32_t>(view.patch_id.size()));
  }
  return view;
}

}  // namespace urbanray::viewfactor
