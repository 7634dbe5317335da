// The Thomas algorithm for a tridiagonal system (Press et al., "Numerical Recipes", 3rd ed.,
// §2.4, routine tridag): O(n), stable without pivoting for the diagonally dominant
// matrices that implicit conduction produces.
#pragma once

#include <vector>

namespace urbanray::energy {

// Solves lower[i] x[i-1] + diagonal[i] x[i] + upper[i] x[i+1] = rhs[i] for x (size n);
// lower[0] and upper[n-1] are ignored. scratch is resized and overwritten.
void solve_tridiagonal(const std::vector<double>& lower, const std::vector<double>& diagonal,
                       const std::vector<double>& upper, const std::vector<double>& rhs,
                       std::vector<double>& x, std::vector<double>& scratch);

}  // namespace urbanray::energy
