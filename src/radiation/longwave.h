// Longwave radiation on every element for one sky state and the current surface temperatures:
//   incoming L_in,i = svf_i L_sky + sum_j F_ij J_j + beyond_i J_g
//   outgoing J_j    = eps_j sigma T_j^4 + (1 - eps_j) L_in,j
// (grey, diffuse surfaces; Kirchhoff: absorptivity = emissivity), solved with the exchange
// solver. The sky's downwelling longwave L_sky is taken as isotropic, so an element receives
// its sky view factor times it. The ground beyond the domain is an open, level field of the
// scene's ground material at air temperature: J_g = eps_g sigma T_air^4 + (1 - eps_g) L_sky.
#pragma once

#include <span>
#include <vector>

#include "radiation/element_surfaces.h"
#include "radiation/exchange_geometry.h"
#include "radiation/exchange_solver.h"
#include "viewfactor/element_factors.h"
#include "viewfactor/sky_view.h"

namespace urbanray::radiation {

struct LongwaveSky {
  double sky_longwave_W_m2 = 0.0;            // downwelling on a horizontal surface
  double beyond_domain_exitance_W_m2 = 0.0;  // J_g
};

class LongwaveSolver {
 public:
  LongwaveSolver(const ElementSurfaces& surfaces, const viewfactor::SkyView& sky_view,
                 const viewfactor::ElementFactors& factors, ExchangeSettings settings = {});

  // incoming_W_m2: in, the start (the last step's); out, L_in. outgoing_W_m2: out, J.
  ExchangeResult solve(const LongwaveSky& sky, std::span<const double> surface_temperature_K,
                       std::span<double> incoming_W_m2, std::span<double> outgoing_W_m2);

 private:
  ExchangeGeometry geometry_;
  ExchangeSettings settings_;
  std::vector<double> external_W_m2_;
  std::vector<double> emitted_W_m2_;
  std::vector<double> reflectance_;
};

}  // namespace urbanray::radiation
