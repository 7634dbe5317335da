// The mean radiant temperature of a person at a six-directional sensor: the temperature of a
// black enclosure in which the person would absorb what they absorb here. The six-directional
// method of Höppe (1992, "Ein neues Verfahren zur Bestimmung der mittleren Strahlungstemperatur
// im Freien", Wetter und Leben 44, 147-151) as Thorsson, Lindberg, Eliasson & Holmer (2007,
// Int. J. Climatol. 27, 1983-1993, eq. 1-2) measure it and SOLWEIG computes it:
//   S_str = a_k sum_i W_i K_i + a_l sum_i W_i L_i,   Tmrt = (S_str / (a_l sigma))^(1/4) - 273.15
// K_i, L_i the shortwave and longwave received from the six directions, W_i the angular
// factors of the posture, a_k = 0.70 and a_l = 0.97 the body's absorptivities.
#pragma once

#include <array>

#include "core/body_posture.h"

namespace urbanray::radiation {

// The weights of the six directions for a posture (core/body_posture.h), in the order of
// kSixDirections (from above, from below, north, east, south, west); each set sums to 1.
std::array<double, 6> posture_weights(Posture posture);

// The absorptivities of the human body (Thorsson et al. 2007, after Höppe 1992).
inline constexpr double kBodyShortwaveAbsorptivity = 0.70;
inline constexpr double kBodyLongwaveAbsorptivity = 0.97;

// Tmrt in C from the shortwave and longwave received from the six directions (W/m2).
double mean_radiant_temperature_C(const std::array<double, 6>& shortwave_W_m2,
                                  const std::array<double, 6>& longwave_W_m2,
                                  Posture posture = Posture::standing);

}  // namespace urbanray::radiation
