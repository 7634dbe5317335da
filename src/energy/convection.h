// Exterior convective heat transfer coefficients driven by the wind.
//
// Choice: urbanray models longwave exchange explicitly (emissivity, sky and surface
// longwave), so the coefficient must be convection alone. The much-quoted
// h = 5.7 + 3.8 v of McAdams (1954) - Jürges' 1924 heated-plate measurements, as used by
// ASHRAE and EnergyPlus' "Simple Combined" family - includes the plate's radiative loss and
// would count longwave twice. Watmuff, Charters & Proctor (1977) removed the radiative part
// from the same data, giving h = 2.8 + 3.0 v; that is urbanray's default. Both take the
// wind speed near the surface (the caller adjusts a met-station wind to that height).
#pragma once

namespace urbanray::energy {

// Watmuff, J. H., Charters, W. W. S. & Proctor, D. (1977), "Solar and wind induced external
// coefficients for solar collectors", COMPLES 2, p. 56: h_c = 2.8 + 3.0 v, W/(m2 K), for
// 0 <= v <= 7 m/s (used above 7 m/s as an extrapolation). The default.
double watmuff_convection_W_m2K(double wind_speed_m_s);

// McAdams, W. H. (1954), "Heat Transmission", 3rd ed., McGraw-Hill: h = 5.7 + 3.8 v,
// W/(m2 K), v < 5 m/s. Combined convection + radiation: only for models that do not
// treat longwave separately.
double mcadams_combined_W_m2K(double wind_speed_m_s);

// The coefficient the energy balance uses: Watmuff et al. (1977), see above.
inline double exterior_convection_W_m2K(double wind_speed_m_s) {
  return watmuff_convection_W_m2K(wind_speed_m_s);
}

}  // namespace urbanray::energy
