#include "energy/tridiagonal.h"

#include "core/check.h"

namespace urbanray::energy {

void solve_tridiagonal(const std::vector<double>& lower, const std::vector<double>& diagonal,
                       const std::vector<double>& upper, const std::vector<double>& rhs,
                       std::vector<double>& x, std::vector<double>& scratch) {
  const std::size_t n = diagonal.size();
  UR_CHECK(n > 0 && lower.size() == n && upper.size() == n && rhs.size() == n,
           "tridiagonal system of consistent size");
  x.resize(n);
  scratch.resize(n);
  // Forward sweep: scratch holds the modified upper diagonal, x the modified right side.
  double pivot = diagonal[0];
  UR_CHECK_NE(pivot, 0.0, "non-singular tridiagonal system");
  x[0] = rhs[0] / pivot;
  for (std::size_t i = 1; i < n; ++i) {
    scratch[i - 1] = upper[i - 1] / pivot;
    pivot = diagonal[i] - lower[i] * scratch[i - 1];
    UR_CHECK_NE(pivot, 0.0, "non-singular tridiagonal system");
    x[i] = (rhs[i] - lower[i] * x[i - 1]) / pivot;
  }
  // Back substitution.
  for (std::size_t i = n - 1; i-- > 0;) x[i] -= scratch[i] * x[i + 1];
}

}  // namespace urbanray::energy
