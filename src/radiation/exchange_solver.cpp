#include "radiation/exchange_solver.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "core/check.h"

namespace urbanray::radiation {

ExchangeResult solve_exchange(const viewfactor::ElementFactors& factors,
                              std::span<const double> external_W_m2,
                              std::span<const double> emitted_W_m2,
                              std::span<const double> reflectance, std::span<double> incoming_W_m2,
                              std::span<double> outgoing_W_m2, const ExchangeSettings& settings) {
  const std::size_t n = factors.element_count();
  UR_CHECK(external_W_m2.size() == n && emitted_W_m2.size() == n && reflectance.size() == n &&
               incoming_W_m2.size() == n && outgoing_W_m2.size() == n,
           "one value per element");
  UR_CHECK(settings.tolerance_W_m2 > 0.0 && settings.max_iterations >= 1,
           "a positive tolerance and at least one sweep");

  const auto update_outgoing = [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t j = range.begin(); j != range.end(); ++j) {
                          outgoing_W_m2[j] = emitted_W_m2[j] + reflectance[j] * incoming_W_m2[j];
                        }
                      });
  };

  ExchangeResult result;
  update_outgoing();
  for (result.iterations = 1; result.iterations <= settings.max_iterations; ++result.iterations) {
    // One Jacobi sweep: H_i from the J of the previous sweep; the largest change.
    result.last_change_W_m2 = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, 1024), 0.0,
        [&](const tbb::blocked_range<std::size_t>& range, double largest) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) {
            double sum = external_W_m2[i];
            for (std::uint32_t k = factors.row_start[i]; k < factors.row_start[i + 1]; ++k) {
              sum += factors.factor[k] * outgoing_W_m2[factors.to_element[k]];
            }
            largest = std::max(largest, std::abs(sum - incoming_W_m2[i]));
            incoming_W_m2[i] = sum;
          }
          return largest;
        },
        [](double a, double b) { return std::max(a, b); });
    update_outgoing();
    if (result.last_change_W_m2 <= settings.tolerance_W_m2) {
      result.converged = true;
      break;
    }
  }
  result.iterations = std::min(result.iterations, settings.max_iterations);
  return result;
}

}  // namespace urbanray::radiation
