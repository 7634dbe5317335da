// The coefficient tables of the NREL Solar Position Algorithm (Reda & Andreas 2004,
// NREL/TP-560-34302): the Earth periodic terms of Table A4.2 (abridged VSOP87, after Meeus,
// "Astronomical Algorithms", 1998) and the nutation terms of Table A4.3 (IAU 1980).
// Only sky/solar_position.cpp reads them.
#pragma once

#include <array>
#include <span>

namespace urbanray::sky::spa_terms {

// One periodic term: A cos(B + C * JME), A in 1e-8 rad (or 1e-8 AU), B in rad, C in rad per
// Julian ephemeris millennium.
struct PeriodicTerm {
  double a, b, c;
};

// Table A4.2, series L0..L5 (heliocentric longitude), B0..B1 (latitude), R0..R4 (radius).
std::span<const std::span<const PeriodicTerm>> longitude_series();
std::span<const std::span<const PeriodicTerm>> latitude_series();
std::span<const std::span<const PeriodicTerm>> radius_series();

// Table A4.3: multiples Y0..Y4 of the fundamental arguments X0..X4 (eq. 15-19), and the
// coefficients (a + b JCE) of sin for Δψ and (c + d JCE) of cos for Δε, in 0.0001 arcsec.
struct NutationTerm {
  std::array<int, 5> y;
  double a, b, c, d;
};
std::span<const NutationTerm> nutation_terms();

}  // namespace urbanray::sky::spa_terms
