// Clear-sky irradiance: extraterrestrial normal irradiance, relative air mass and the
// Ineichen & Perez (2002) clear-sky model with Linke turbidity. Used by the synthetic
// clear-sky weather mode and by the Perez sky (air mass, extraterrestrial irradiance).
#pragma once

namespace urbanray::sky {

// The solar constant used by Ineichen & Perez (2002) and by Perez et al. (1990): 1367 W/m2
// (the WMO 1981 value).
inline constexpr double kSolarConstant_W_m2 = 1367.0;

// Default Linke turbidity of the synthetic clear sky: 3, a moderately clear mid-latitude
// sky. Monthly climatologies (Remund et al. 2003, SoDa/Meteonorm maps) put rural Europe and
// North America mostly between 2.5 and 4 and cities between 3 and 5; a very clean mountain sky
// is near 2.
inline constexpr double kDefaultLinkeTurbidity = 3.0;

// Sun-earth distance correction (r0/r)^2 for day of year 1..366: Spencer, J. W. (1971),
// "Fourier series representation of the position of the sun", Search 2(5), 172: the
// E0 series, day angle Gamma = 2 pi (n - 1) / 365.
double eccentricity_correction(int day_of_year);

// Extraterrestrial irradiance on a plane normal to the sun, W/m2: 1367 W/m2 times Spencer's
// eccentricity correction.
double extraterrestrial_normal_irradiance_W_m2(int day_of_year);

// Relative optical air mass, Kasten, F. & Young, A. T. (1989), "Revised optical air mass
// tables and approximation formula", Applied Optics 28(22), 4735-4738:
//   m = 1 / (cos z + 0.50572 (96.07995 - z)^-1.6364), z in degrees.
// Defined for 0 <= z <= 90 (m(0) = 0.9997, m(90) = 37.9); returns +infinity for z > 90
// (the sun is below the horizon: no optical path).
double relative_air_mass(double zenith_deg);

struct ClearSkyParameters {
  double elevation_m = 0.0;                         // site altitude above sea level
  double linke_turbidity = kDefaultLinkeTurbidity;  // air-mass-2 Linke turbidity, >= 1
  // Ineichen & Perez's corrigendum (Solar Energy 73(4), 311) multiplies GHI by
  // exp(0.01 AM^1.8). It raises GHI without bound as the sun nears the horizon (at zenith 89
  // with TL 3 GHI rises from about 1 to 39 W/m2), so it is off by default; the paper's main
  // form (Solar Energy 73(3), 156) has no such factor.
  bool high_air_mass_factor = false;
};

// Throws InputError (no file location: the scene reader adds it) when linke_turbidity < 1
// or > 10, or elevation_m is outside [-500, 9000] m.
void validate(const ClearSkyParameters& parameters);

struct ClearSkyIrradiance {
  double dni_W_m2 = 0.0;  // direct normal
  double dhi_W_m2 = 0.0;  // diffuse horizontal
  double ghi_W_m2 = 0.0;  // global horizontal = dni cos z + dhi
};

// Ineichen, P. & Perez, R. (2002), "A new airmass independent formulation for the Linke
// turbidity coefficient", Solar Energy 73(3), 151-157, with h the elevation in m:
//   fh1 = exp(-h/8000), fh2 = exp(-h/1250), cg1 = 5.09e-5 h + 0.868, cg2 = 3.92e-5 h + 0.0387
//   GHI = cg1 I0 cos z exp(-cg2 AM (fh1 + fh2 (TL - 1)))                       (p. 156)
//   DNI = b I0 exp(-0.09 AM (TL - 1)),  b = 0.664 + 0.163 / fh1                 (p. 156)
//   DNI <= GHI (1 - (0.1 - 0.2 exp(-TL)) / (0.1 + 0.882 / fh1)) / cos z           (p. 157)
//   DHI = GHI - DNI cos z.
// AM is the relative air mass of Kasten & Young (1989): the altitude enters through fh1
// (which scales the Rayleigh part like the pressure) and fh2, so AM is not pressure-corrected
// again. All zero for zenith >= 90.
ClearSkyIrradiance ineichen_perez_clear_sky(double zenith_deg, int day_of_year,
                                            const ClearSkyParameters& parameters = {});

}  // namespace urbanray::sky
