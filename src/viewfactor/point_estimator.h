// The Monte Carlo estimator shared by the sky view and element factors.
//
// Each sample point k of an element traces M rays and yields a fraction f_k of them reaching
// the target (sky, element j, or beyond the domain). The element's estimate is the mean over
// its n points, F = (1/n) sum_k f_k, and its standard error is the between-point one,
//   SE = sqrt( sum_k (f_k - F)^2 / (n (n - 1)) ),
// which counts both the ray noise within a point and the variation between points. It treats
// the points as independent draws, so with the stratified points and directions used here it
// overestimates the true error (stratification only removes variance): a conservative SE.
// With one point (n = 1) it falls back to the binomial SE of its M rays, sqrt(F (1 - F) / M),
// again an upper bound for stratified directions.
#pragma once

#include <algorithm>
#include <cmath>

namespace urbanray::viewfactor {

struct PointSums {
  double sum = 0.0;     // sum_k f_k
  double sum_sq = 0.0;  // sum_k f_k^2

  void add(double f) {
    sum += f;
    sum_sq += f * f;
  }
};

struct Estimate {
  double mean = 0.0;
  double stderr_ = 0.0;
};

inline Estimate estimate_from(const PointSums& sums, double point_count, double rays_per_point) {
  if (point_count <= 0.0) return {};
  const double mean = sums.sum / point_count;
  if (point_count < 2.0) {
    return {mean, std::sqrt(std::max(0.0, mean * (1.0 - mean)) / rays_per_point)};
  }
  // sum (f - F)^2 = sum f^2 - n F^2; clamp the rounding of a zero variance.
  const double squares = std::max(0.0, sums.sum_sq - point_count * mean * mean);
  return {mean, std::sqrt(squares / (point_count * (point_count - 1.0)))};
}

}  // namespace urbanray::viewfactor
