// Diffuse (Lambertian) radiative exchange between elements over the sparse view factors:
// the radiosity method (Goral, Torrance, Greenberg & Battaile 1984, "Modeling the interaction
// of light between diffuse surfaces", SIGGRAPH; Modest, "Radiative Heat Transfer", 3rd ed.,
// ch. 5, the net radiation method), written for the irradiance H_i arriving at element i:
//
//   H_i = H0_i + sum_j F_ij J_j,    J_j = e_j + r_j H_j,
//
// where H0_i is what arrives from outside the surfaces (sky, ground beyond the domain, the
// sun), e_j what element j emits (0 for shortwave, eps sigma T^4 for longwave) and r_j its
// diffuse reflectance (albedo, or 1 - eps). F_ij B_j is the irradiance on i from a Lambertian
// j of radiosity B_j (reciprocity: A_i F_ij = A_j F_ji).
//
// Solved by Jacobi iteration, H <- H0 + F (e + r H), started from the caller's H (the last
// step's solution is a good start). Each sweep contracts the error by at most
// max_i sum_j F_ij r_j < 1, so it converges for any start; it stops once no element's H
// changed by more than the tolerance in a sweep. Rows are independent within a sweep, so the
// sweep runs in parallel and the result does not depend on the thread count.
#pragma once

#include <span>

#include "viewfactor/element_factors.h"

namespace urbanray::radiation {

struct ExchangeSettings {
  double tolerance_W_m2 = 1e-3;  // largest change of any H_i in the last sweep
  int max_iterations = 1000;
};

struct ExchangeResult {
  int iterations = 0;
  double last_change_W_m2 = 0.0;  // the largest |Delta H_i| of the last sweep
  bool converged = false;
};

// incoming_W_m2: in, the start; out, the solution H. outgoing_W_m2: out, J = e + r H.
// Every span has one value per element of `factors`.
ExchangeResult solve_exchange(const viewfactor::ElementFactors& factors,
                              std::span<const double> external_W_m2,
                              std::span<const double> emitted_W_m2,
                              std::span<const double> reflectance, std::span<double> incoming_W_m2,
                              std::span<double> outgoing_W_m2,
                              const ExchangeSettings& settings = {});

}  // namespace urbanray::radiation
