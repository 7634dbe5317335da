#include "radiation/mean_radiant_temperature.h"

#include <cmath>

#include "core/physical_constants.h"

namespace urbanray::radiation {

std::array<double, 6> posture_weights(Posture posture) {
  switch (posture) {
    case Posture::standing: return {0.06, 0.06, 0.22, 0.22, 0.22, 0.22};
    case Posture::sphere: break;
  }
  constexpr double kSixth = 1.0 / 6.0;
  return {kSixth, kSixth, kSixth, kSixth, kSixth, kSixth};
}

double mean_radiant_temperature_C(const std::array<double, 6>& shortwave_W_m2,
                                  const std::array<double, 6>& longwave_W_m2, Posture posture) {
  const std::array<double, 6> weights = posture_weights(posture);
  double absorbed_W_m2 = 0.0;  // S_str, Thorsson et al. 2007 eq. 1
  for (std::size_t i = 0; i < 6; ++i) {
    absorbed_W_m2 += weights[i] * (kBodyShortwaveAbsorptivity * shortwave_W_m2[i] +
                                   kBodyLongwaveAbsorptivity * longwave_W_m2[i]);
  }
  // Eq. 2: the black-body temperature whose emission, absorbed as longwave, is S_str.
  return std::pow(absorbed_W_m2 / (kBodyLongwaveAbsorptivity * kStefanBoltzmann_W_m2_K4), 0.25) -
         kZeroCelsius_K;
}

}  // namespace urbanray::radiation
