#include "viewfactor/element_factors.h"

#include <algorithm>
#include <utility>

#include "core/check.h"

namespace urbanray::viewfactor {
namespace {

std::ptrdiff_t find_entry(const ElementFactors& f, std::uint32_t i, std::uint32_t j) {
  const auto first = f.to_element.begin() + f.row_start[i];
  const auto last = f.to_element.begin() + f.row_start[i + 1];
  const auto it = std::lower_bound(first, last, j);
  if (it == last || *it != j) return -1;
  return it - f.to_element.begin();
}

}  // namespace

double ElementFactors::factor_between(std::uint32_t i, std::uint32_t j) const {
  const std::ptrdiff_t k = find_entry(*this, i, j);
  return k < 0 ? 0.0 : factor[static_cast<std::size_t>(k)];
}

double ElementFactors::stderr_between(std::uint32_t i, std::uint32_t j) const {
  const std::ptrdiff_t k = find_entry(*this, i, j);
  return k < 0 ? 0.0 : factor_stderr[static_cast<std::size_t>(k)];
}

double ElementFactors::row_sum(std::uint32_t i) const {
  double sum = 0.0;
  for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k) sum += factor[k];
  return sum;
}

ElementFactorAccumulator::ElementFactorAccumulator(std::vector<std::uint32_t> points_per_element,
                                                   int rays_per_point)
    : points_per_element_(std::move(points_per_element)), rays_per_point_(rays_per_point) {
  result_.row_start.reserve(points_per_element_.size() + 1);
  result_.row_start.push_back(0);
}

void ElementFactorAccumulator::close_rows_through(std::uint32_t element) {
  while (result_.row_start.size() <= element + 1u) {
    const auto row = static_cast<std::uint32_t>(result_.row_start.size() - 1);
    if (row == open_element_ && !open_row_.empty()) {
      std::vector<std::pair<std::uint32_t, PointSums>> entries(open_row_.begin(), open_row_.end());
      std::sort(entries.begin(), entries.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      const double points = static_cast<double>(points_per_element_[row]);
      for (const auto& [j, sums] : entries) {
        const Estimate e = estimate_from(sums, points, static_cast<double>(rays_per_point_));
        result_.to_element.push_back(j);
        result_.factor.push_back(e.mean);
        result_.factor_stderr.push_back(e.stderr_);
      }
      open_row_.clear();
    }
    result_.row_start.push_back(static_cast<std::uint32_t>(result_.to_element.size()));
  }
}

void ElementFactorAccumulator::add(const PointOutcome& outcome) {
  UR_CHECK_GE(outcome.element_id, open_element_, "points arrive grouped by element, in order");
  if (outcome.element_id != open_element_) {
    close_rows_through(outcome.element_id - 1);
    open_element_ = outcome.element_id;
  }
  // Count the rays per target element: sort, then run lengths.
  scratch_.assign(outcome.hit_elements.begin(), outcome.hit_elements.end());
  std::sort(scratch_.begin(), scratch_.end());
  const double m = static_cast<double>(outcome.ray_count);
  for (std::size_t a = 0; a < scratch_.size();) {
    std::size_t b = a;
    while (b < scratch_.size() && scratch_[b] == scratch_[a]) ++b;
    open_row_[scratch_[a]].add(static_cast<double>(b - a) / m);
    a = b;
  }
}

ElementFactors ElementFactorAccumulator::finish() {
  if (!points_per_element_.empty()) {
    close_rows_through(static_cast<std::uint32_t>(points_per_element_.size() - 1));
  }
  return std::move(result_);
}

}  // namespace urbanray::viewfactor
