#include "radiation/exchange_solver.h"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/physical_constants.h"

namespace urbanray::radiation {
namespace {

// Dense rows -> the CSR ElementFactors the solver takes.
viewfactor::ElementFactors factors_of(const std::vector<std::vector<double>>& dense) {
  viewfactor::ElementFactors factors;
  factors.row_start.push_back(0);
  for (const auto& row : dense) {
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (row[j] == 0.0) continue;
      factors.to_element.push_back(static_cast<std::uint32_t>(j));
      factors.factor.push_back(row[j]);
      factors.factor_stderr.push_back(0.0);
    }
    factors.row_start.push_back(static_cast<std::uint32_t>(factors.to_element.size()));
  }
  return factors;
}

TEST(ExchangeSolver, InfiniteParallelPlatesExchangeTheClosedFormFlux) {
  // Two grey infinite plates facing each other (F12 = F21 = 1): the net flux from 1 to 2 is
  // sigma (T1^4 - T2^4) / (1/eps1 + 1/eps2 - 1) (Modest, Radiative Heat Transfer, 3rd ed.,
  // eq. 5.36; Incropera et al., eq. 13.24).
  const double eps1 = 0.8, eps2 = 0.5, t1_K = 350.0, t2_K = 300.0;
  const auto factors = factors_of({{0.0, 1.0}, {1.0, 0.0}});
  const std::vector<double> external{0.0, 0.0};
  const std::vector<double> emitted{eps1 * black_body_exitance_W_m2(t1_K),
                                    eps2 * black_body_exitance_W_m2(t2_K)};
  const std::vector<double> reflectance{1.0 - eps1, 1.0 - eps2};
  std::vector<double> incoming{0.0, 0.0}, outgoing{0.0, 0.0};
  const ExchangeResult result =
      solve_exchange(factors, external, emitted, reflectance, incoming, outgoing, {1e-9, 10000});
  ASSERT_TRUE(result.converged);
  const double expected_W_m2 = (black_body_exitance_W_m2(t1_K) - black_body_exitance_W_m2(t2_K)) /
                               (1.0 / eps1 + 1.0 / eps2 - 1.0);
  EXPECT_NEAR(outgoing[0] - incoming[0], expected_W_m2, 1e-6);
  EXPECT_NEAR(incoming[1] - outgoing[1], expected_W_m2, 1e-6);
}

TEST(ExchangeSolver, StreetCanyonMatchesTheDirectSolution) {
  // An infinite canyon of H/W = 1 (Harman, Best & Belcher 2004): floor->wall (each)
  // (1 - (sqrt 2 - 1)) / 2, wall->wall sqrt 2 - 1, wall->floor (1 - wall->wall) / 2.
  const double ww = std::sqrt(2.0) - 1.0;
  const double wf = (1.0 - ww) / 2.0;
  const double fw = (1.0 - (std::sqrt(2.0) - 1.0)) / 2.0;
  const std::vector<std::vector<double>> f = {{0.0, fw, fw}, {wf, 0.0, ww}, {wf, ww, 0.0}};
  const auto factors = factors_of(f);
  const std::vector<double> external{800.0, 250.0, 60.0};  // floor, sunlit wall, shaded wall
  const std::vector<double> albedo{0.12, 0.3, 0.4};
  const std::vector<double> none(3, 0.0);
  std::vector<double> incoming = external, outgoing(3, 0.0);
  ASSERT_TRUE(
      solve_exchange(factors, external, none, albedo, incoming, outgoing, {1e-10, 1000}).converged);

  // (I - F R) H = H0 by Cramer's rule.
  std::array<std::array<double, 3>, 3> a{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a[i][j] = (i == j ? 1.0 : 0.0) - f[i][j] * albedo[j];
  }
  const auto det = [](const std::array<std::array<double, 3>, 3>& m) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  for (int k = 0; k < 3; ++k) {
    auto m = a;
    for (int i = 0; i < 3; ++i) m[i][k] = external[i];
    EXPECT_NEAR(incoming[k], det(m) / d, 1e-8) << k;
    EXPECT_NEAR(outgoing[k], albedo[k] * det(m) / d, 1e-8) << k;
  }
}

TEST(ExchangeSolver, ReportsAnUnconvergedSolve) {
  const auto factors = factors_of({{0.0, 1.0}, {1.0, 0.0}});
  const std::vector<double> external{100.0, 0.0}, none(2, 0.0), albedo{0.9, 0.9};
  std::vector<double> incoming(2, 0.0), outgoing(2, 0.0);
  const ExchangeResult result =
      solve_exchange(factors, external, none, albedo, incoming, outgoing, {1e-6, 3});
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.iterations, 3);
  EXPECT_GT(result.last_change_W_m2, 1e-6);
}

}  // namespace
}  // namespace urbanray::radiation
