// Physical constants and the black-body exitance, shared by the radiation and energy models.
#pragma once

namespace urbanray {

// Stefan-Boltzmann constant, CODATA 2018 (exact given the SI defining constants).
inline constexpr double kStefanBoltzmann_W_m2_K4 = 5.670374419e-8;

// 0 degrees Celsius in kelvin: T_K = T_C + kZeroCelsius_K (BIPM, the SI Brochure, 2.3.1).
inline constexpr double kZeroCelsius_K = 273.15;

inline double black_body_exitance_W_m2(double temperature_K) {
  const double t2 = temperature_K * temperature_K;
  return kStefanBoltzmann_W_m2_K4 * t2 * t2;
}

}  // namespace urbanray
