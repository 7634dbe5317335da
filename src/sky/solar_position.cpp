#include "sky/solar_position.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/angles.h"
#include "core/input_error.h"
#include "core/number_format.h"
#include "sky/delta_t.h"
#include "sky/solar_position_terms.h"

namespace urbanray::sky {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kJ2000 = 2451545.0;  // JD of 2000-01-01 12:00 TT

// Reduce an angle to [0, 360) (the paper's "limit to the range 0 to 360").
double limit_degrees(double angle_deg) {
  const double reduced = std::fmod(angle_deg, 360.0);
  return reduced < 0.0 ? reduced + 360.0 : reduced;
}
// Reduce an angle to [-180, 180].
double limit_degrees_180(double angle_deg) {
  const double reduced = limit_degrees(angle_deg);
  return reduced > 180.0 ? reduced - 360.0 : reduced;
}
// The fractional part, in [0, 1) (A.2: "limit to the range 0 to 1").
double limit_zero_to_one(double value) { return value - std::floor(value); }

// Eq. 9-12: sum over the series X0..Xn of (Σ A cos(B + C JME)) JME^i, over 1e8.
double earth_series(std::span<const std::span<const spa_terms::PeriodicTerm>> series, double jme) {
  double sum = 0.0;
  double power = 1.0;
  for (const auto& terms : series) {
    double partial = 0.0;
    for (const auto& term : terms) partial += term.a * std::cos(term.b + term.c * jme);
    sum += partial * power;
    power *= jme;
  }
  return sum / 1e8;
}

// The geocentric position of the sun at a Julian ephemeris century (section 3.2-3.8).
struct Geocentric {
  double l_deg, b_deg, r_au;            // heliocentric longitude, latitude, radius (3.2)
  double theta_deg, beta_deg;           // geocentric longitude and latitude (3.3)
  double delta_psi_deg, delta_eps_deg;  // nutation (3.4)
  double epsilon_deg;                   // true obliquity of the ecliptic (3.5)
  double delta_tau_deg;                 // aberration (3.6)
  double lambda_deg;                    // apparent sun longitude (3.7)
  double alpha_deg, delta_deg;          // geocentric right ascension and declination (3.9-3.10)
};

Geocentric geocentric_sun(double jce) {
  const double jme = jce / 10.0;  // eq. 8
  Geocentric g{};
  // 3.2: Earth heliocentric longitude, latitude and radius vector (eq. 9-12).
  g.l_deg = limit_degrees(degrees(earth_series(spa_terms::longitude_series(), jme)));
  g.b_deg = degrees(earth_series(spa_terms::latitude_series(), jme));
  g.r_au = earth_series(spa_terms::radius_series(), jme);
  // 3.3: geocentric longitude and latitude (eq. 13-14).
  g.theta_deg = limit_degrees(g.l_deg + 180.0);
  g.beta_deg = -g.b_deg;
  // 3.4: nutation in longitude and obliquity (eq. 15-23), fundamental arguments in degrees:
  // X0 mean elongation of the moon from the sun, X1 mean anomaly of the sun, X2 mean anomaly of
  // the moon, X3 moon's argument of latitude, X4 longitude of the moon's ascending node.
  const double jce2 = jce * jce;
  const double jce3 = jce2 * jce;
  const double x[5] = {
      297.85036 + 445267.111480 * jce - 0.0019142 * jce2 + jce3 / 189474.0,
      357.52772 + 35999.050340 * jce - 0.0001603 * jce2 - jce3 / 300000.0,
      134.96298 + 477198.867398 * jce + 0.0086972 * jce2 + jce3 / 56250.0,
      93.27191 + 483202.017538 * jce - 0.0036825 * jce2 + jce3 / 327270.0,
      125.04452 - 1934.136261 * jce + 0.0020708 * jce2 + jce3 / 450000.0,
  };
  double sum_psi = 0.0;
  double sum_eps = 0.0;
  for (const auto& term : spa_terms::nutation_terms()) {
    double argument_deg = 0.0;
    for (int j = 0; j < 5; ++j) argument_deg += x[j] * term.y[j];
    const double argument = radians(argument_deg);
    sum_psi += (term.a + term.b * jce) * std::sin(argument);
    sum_eps += (term.c + term.d * jce) * std::cos(argument);
  }
  g.delta_psi_deg = sum_psi / 36000000.0;  // 0.0001 arcsec -> degrees (eq. 22-23)
  g.delta_eps_deg = sum_eps / 36000000.0;
  // 3.5: true obliquity of the ecliptic (eq. 24-25), U in units of 10000 years.
  const double u = jme / 10.0;
  const double epsilon0_arcsec =
      84381.448 +
      u * (-4680.93 +
           u * (-1.55 +
                u * (1999.25 +
                     u * (-51.38 +
                          u * (-249.67 +
                               u * (-39.05 + u * (7.12 + u * (27.87 + u * (5.79 + u * 2.45)))))))));
  g.epsilon_deg = epsilon0_arcsec / 3600.0 + g.delta_eps_deg;
  // 3.6-3.7: aberration correction and apparent sun longitude (eq. 26-27).
  g.delta_tau_deg = -20.4898 / (3600.0 * g.r_au);
  g.lambda_deg = g.theta_deg + g.delta_psi_deg + g.delta_tau_deg;
  // 3.9-3.10: geocentric right ascension and declination (eq. 30-31).
  const double lambda = radians(g.lambda_deg);
  const double epsilon = radians(g.epsilon_deg);
  const double beta = radians(g.beta_deg);
  g.alpha_deg = limit_degrees(
      degrees(std::atan2(std::sin(lambda) * std::cos(epsilon) - std::tan(beta) * std::sin(epsilon),
                         std::cos(lambda))));
  g.delta_deg = degrees(std::asin(std::sin(beta) * std::cos(epsilon) +
                                  std::cos(beta) * std::sin(epsilon) * std::sin(lambda)));
  return g;
}

// 3.8: apparent sidereal time at Greenwich (eq. 28-29), jd in UT.
double apparent_sidereal_time_deg(double jd, double delta_psi_deg, double epsilon_deg) {
  const double jc = (jd - kJ2000) / 36525.0;
  const double nu0 = limit_degrees(280.46061837 + 360.98564736629 * (jd - kJ2000) +
                                   jc * jc * (0.000387933 - jc / 38710000.0));
  return nu0 + delta_psi_deg * std::cos(radians(epsilon_deg));
}

double julian_ephemeris_century(double jde) { return (jde - kJ2000) / 36525.0; }

void require_range(const char* name, double value, double low, double high, const char* unit) {
  if (!(value >= low && value <= high)) {
    throw InputError(std::string(name) + " " + format_number(value) + ": out of range; expected " +
                     format_number(low) + ".." + format_number(high) + " " + unit);
  }
}

// The sun's apparent radius in degrees. Below -(radius + refraction) the refraction formula
// (eq. 42) is meaningless: the sun is wholly below even the refracted horizon. The same sum is
// the sunrise/sunset altitude h0' of A.2 (-0.8333° with the default refraction 0.5667°).
constexpr double kSunRadiusDeg = 0.26667;

}  // namespace

void validate(const SolarInput& input) {
  validate(input.time, "time");
  require_range("latitude", input.latitude_deg, -90.0, 90.0, "degrees");
  require_range("longitude", input.longitude_deg, -180.0, 180.0, "degrees (east positive)");
  require_range("elevation", input.elevation_m, -1000.0, 100000.0, "m above sea level");
  require_range("pressure", input.pressure_mbar, 1.0, 1200.0, "mbar (hPa)");
  require_range("temperature", input.temperature_C, -100.0, 100.0, "degrees C");
  if (input.delta_t_s) require_range("delta T", *input.delta_t_s, -8000.0, 8000.0, "s");
  require_range("delta UT1", input.delta_ut1_s, -1.0, 1.0, "s");
  require_range("slope", input.slope_deg, 0.0, 180.0, "degrees from horizontal");
  require_range("azimuth rotation", input.azimuth_rotation_deg, -360.0, 360.0,
                "degrees from south, west positive");
  require_range("atmospheric refraction", input.atmospheric_refraction_deg, 0.0, 5.0, "degrees");
}

SolarPosition solar_position(const SolarInput& input) {
  validate(input);
  SolarPosition p;
  // 3.1: Julian day, ephemeris day, century and millennium (eq. 4-8).
  p.delta_t_s = input.delta_t_s ? *input.delta_t_s : delta_t_s(decimal_year(input.time));
  p.julian_day = julian_day_ut(input.time, input.delta_ut1_s);
  p.julian_ephemeris_day = p.julian_day + p.delta_t_s / 86400.0;
  p.julian_century = (p.julian_day - kJ2000) / 36525.0;
  p.julian_ephemeris_century = julian_ephemeris_century(p.julian_ephemeris_day);
  p.julian_ephemeris_millennium = p.julian_ephemeris_century / 10.0;

  // 3.2-3.10: the geocentric sun.
  const Geocentric g = geocentric_sun(p.julian_ephemeris_century);
  p.heliocentric_longitude_deg = g.l_deg;
  p.heliocentric_latitude_deg = g.b_deg;
  p.earth_radius_vector_au = g.r_au;
  p.geocentric_longitude_deg = g.theta_deg;
  p.geocentric_latitude_deg = g.beta_deg;
  p.nutation_longitude_deg = g.delta_psi_deg;
  p.nutation_obliquity_deg = g.delta_eps_deg;
  p.true_obliquity_deg = g.epsilon_deg;
  p.aberration_correction_deg = g.delta_tau_deg;
  p.apparent_sun_longitude_deg = g.lambda_deg;
  p.apparent_sidereal_time_deg =
      apparent_sidereal_time_deg(p.julian_day, g.delta_psi_deg, g.epsilon_deg);
  p.geocentric_right_ascension_deg = g.alpha_deg;
  p.geocentric_declination_deg = g.delta_deg;

  // 3.11: observer local hour angle (eq. 32), westward from the meridian.
  p.observer_hour_angle_deg =
      limit_degrees(p.apparent_sidereal_time_deg + input.longitude_deg - g.alpha_deg);

  // 3.12: topocentric right ascension and declination: parallax of the observer's position
  // off the Earth's centre (eq. 33-39); 0.99664719 = 1 - flattening, 6378140 m the equatorial
  // radius.
  p.equatorial_horizontal_parallax_deg = 8.794 / (3600.0 * g.r_au);
  const double xi = radians(p.equatorial_horizontal_parallax_deg);
  const double phi = radians(input.latitude_deg);
  const double u = std::atan(0.99664719 * std::tan(phi));
  const double x = std::cos(u) + input.elevation_m / 6378140.0 * std::cos(phi);
  const double y = 0.99664719 * std::sin(u) + input.elevation_m / 6378140.0 * std::sin(phi);
  const double h = radians(p.observer_hour_angle_deg);
  const double delta = radians(g.delta_deg);
  const double denominator = std::cos(delta) - x * std::sin(xi) * std::cos(h);
  const double delta_alpha = std::atan2(-x * std::sin(xi) * std::sin(h), denominator);
  p.parallax_right_ascension_deg = degrees(delta_alpha);
  p.topocentric_right_ascension_deg = g.alpha_deg + p.parallax_right_ascension_deg;
  const double delta_prime =
      std::atan2((std::sin(delta) - y * std::sin(xi)) * std::cos(delta_alpha), denominator);
  p.topocentric_declination_deg = degrees(delta_prime);

  // 3.13: topocentric local hour angle (eq. 40).
  p.topocentric_hour_angle_deg = p.observer_hour_angle_deg - p.parallax_right_ascension_deg;
  const double h_prime = radians(p.topocentric_hour_angle_deg);

  // 3.14: topocentric elevation without and with atmospheric refraction (eq. 41-43), and the
  // zenith angle (eq. 44). Refraction (Bennett's formula, scaled for pressure and temperature)
  // is applied only while part of the sun can be above the refracted horizon.
  p.elevation_no_refraction_deg =
      degrees(std::asin(std::sin(phi) * std::sin(delta_prime) +
                        std::cos(phi) * std::cos(delta_prime) * std::cos(h_prime)));
  const double e0 = p.elevation_no_refraction_deg;
  if (e0 >= -(kSunRadiusDeg + input.atmospheric_refraction_deg)) {
    p.refraction_correction_deg = (input.pressure_mbar / 1010.0) *
                                  (283.0 / (273.0 + input.temperature_C)) * 1.02 /
                                  (60.0 * std::tan(radians(e0 + 10.3 / (e0 + 5.11))));
  }
  p.apparent_elevation_deg = e0 + p.refraction_correction_deg;
  p.zenith_deg = 90.0 - e0;
  p.apparent_zenith_deg = 90.0 - p.apparent_elevation_deg;

  // 3.15: topocentric azimuth (eq. 45-46): Γ from south, westward; Φ from north, eastward.
  p.astronomical_azimuth_deg = limit_degrees(
      degrees(std::atan2(std::sin(h_prime), std::cos(h_prime) * std::sin(phi) -
                                                std::tan(delta_prime) * std::cos(phi))));
  p.azimuth_deg = limit_degrees(p.astronomical_azimuth_deg + 180.0);

  // 3.16: incidence angle on a surface of slope ω and azimuth rotation γ (eq. 47), with the
  // refracted zenith angle θ as in the paper.
  const double theta = radians(p.apparent_zenith_deg);
  const double omega = radians(input.slope_deg);
  const double gamma = radians(input.azimuth_rotation_deg);
  const double cos_incidence =
      std::cos(theta) * std::cos(omega) +
      std::sin(omega) * std::sin(theta) * std::cos(radians(p.astronomical_azimuth_deg) - gamma);
  p.incidence_deg = degrees(std::acos(std::clamp(cos_incidence, -1.0, 1.0)));

  // A.1: equation of time from the sun's mean longitude M (eq. A1-A2), in minutes, brought
  // into ±20 min.
  const double jme = p.julian_ephemeris_millennium;
  const double m_deg = limit_degrees(
      280.4664567 + jme * (360007.6982779 +
                           jme * (0.03032028 + jme * (1.0 / 49931.0 +
                                                      jme * (-1.0 / 15300.0 - jme / 2000000.0)))));
  double e_min =
      4.0 * (m_deg - 0.0057183 - g.alpha_deg + g.delta_psi_deg * std::cos(radians(g.epsilon_deg)));
  e_min = std::fmod(e_min, 1440.0);
  if (e_min > 20.0) e_min -= 1440.0;
  if (e_min < -20.0) e_min += 1440.0;
  p.equation_of_time_min = e_min;
  return p;
}

namespace {

// Appendix A.2 for the date of input.time. Each event's time, a fraction m of the UT day
// counted from 0 UT of that date, is brought into the day [window_start, window_start + 1):
// the UT day [0, 1) as in the paper, or the local day starting at local midnight. Returned as
// local clock hours (the paper: the time of day; local_day: hours from local midnight).
SunTimes rise_transit_set(const SolarInput& input, bool local_day) {
  const double window_start = local_day ? -input.time.utc_offset_h / 24.0 : 0.0;
  validate(input);
  const double delta_t = input.delta_t_s ? *input.delta_t_s : delta_t_s(decimal_year(input.time));
  // A.2.1: apparent sidereal time at Greenwich at 0 UT of the date (ΔT = 0).
  const double jd0 = julian_day(input.time.year, input.time.month, input.time.day);
  const Geocentric at0 = geocentric_sun(julian_ephemeris_century(jd0));
  const double nu = apparent_sidereal_time_deg(jd0, at0.delta_psi_deg, at0.epsilon_deg);
  // A.2.2: geocentric right ascension and declination at 0 TT of the day before, the day and
  // the day after.
  const Geocentric before = geocentric_sun(julian_ephemeris_century(jd0 - 1.0));
  const Geocentric after = geocentric_sun(julian_ephemeris_century(jd0 + 1.0));
  const double alpha[3] = {before.alpha_deg, at0.alpha_deg, after.alpha_deg};
  const double delta[3] = {before.delta_deg, at0.delta_deg, after.delta_deg};

  const double sigma = input.longitude_deg;
  const double phi = radians(input.latitude_deg);
  // A.2.3: approximate sun transit time, fraction of the UT day.
  const double m0 = (alpha[1] - sigma - nu) / 360.0;
  // A.2.4-5: local hour angle at sunrise and sunset; beyond ±1 the sun never reaches h0'.
  const double h0p = -(kSunRadiusDeg + input.atmospheric_refraction_deg);
  const double cos_h0 = (std::sin(radians(h0p)) - std::sin(phi) * std::sin(radians(delta[1]))) /
                        (std::cos(phi) * std::cos(radians(delta[1])));
  SunTimes times;
  if (cos_h0 < -1.0) times.kind = DayKind::polar_day;
  if (cos_h0 > 1.0) times.kind = DayKind::polar_night;
  const double h0_deg =
      times.kind == DayKind::normal ? degrees(std::acos(cos_h0)) : 0.0;  // 0..180 by acos
  // A.2.6-7: approximate transit, sunrise and sunset as fractions of the day, in 0..1.
  const auto in_window = [&](double fraction) {
    return window_start + limit_zero_to_one(fraction - window_start);
  };
  const double m[3] = {in_window(m0), in_window(m0 - h0_deg / 360.0),
                       in_window(m0 + h0_deg / 360.0)};

  // A.2.10: interpolation of α and δ; a jump of a day's motion over 2° means α wrapped at
  // 360°, and the difference is taken modulo one turn.
  const auto limited = [](double difference) {
    return std::fabs(difference) > 2.0 ? limit_zero_to_one(difference) : difference;
  };
  const double a = limited(alpha[1] - alpha[0]);
  const double b = limited(alpha[2] - alpha[1]);
  const double c = b - a;
  const double a_prime = limited(delta[1] - delta[0]);
  const double b_prime = limited(delta[2] - delta[1]);
  const double c_prime = b_prime - a_prime;

  double h_prime_deg[3];
  double altitude_deg[3];
  double delta_i[3];
  for (int i = 0; i < 3; ++i) {
    const double nu_i = nu + 360.985647 * m[i];   // A.2.8
    const double n_i = m[i] + delta_t / 86400.0;  // A.2.9
    const double alpha_i = alpha[1] + n_i * (a + b + c * n_i) / 2.0;
    delta_i[i] = delta[1] + n_i * (a_prime + b_prime + c_prime * n_i) / 2.0;
    h_prime_deg[i] = limit_degrees_180(nu_i + sigma - alpha_i);  // A.2.11
    altitude_deg[i] = degrees(std::asin(                         // A.2.12
        std::sin(phi) * std::sin(radians(delta_i[i])) +
        std::cos(phi) * std::cos(radians(delta_i[i])) * std::cos(radians(h_prime_deg[i]))));
  }
  const auto to_local_hours = [&](double fraction_of_ut_day) {
    const double local_day_fraction = fraction_of_ut_day + input.time.utc_offset_h / 24.0;
    // The paper's clock time of day; in the local-day window the fraction is already that of
    // the local date (up to the last Newton step, which may cross midnight).
    return 24.0 * (local_day ? local_day_fraction : limit_zero_to_one(local_day_fraction));
  };
  // A.2.13: sun transit.
  times.transit_h = to_local_hours(m[0] - h_prime_deg[0] / 360.0);
  if (times.kind == DayKind::normal) {
    // A.2.14-15: sunrise and sunset, one Newton step from the approximations.
    const auto event = [&](int i) {
      return m[i] + (altitude_deg[i] - h0p) / (360.0 * std::cos(radians(delta_i[i])) *
                                               std::cos(phi) * std::sin(radians(h_prime_deg[i])));
    };
    times.sunrise_h = to_local_hours(event(1));
    times.sunset_h = to_local_hours(event(2));
  }
  return times;
}

}  // namespace

SunTimes sun_times_spa_ut_day(const SolarInput& input) { return rise_transit_set(input, false); }

SunTimes sun_times(const SolarInput& input) {
  // Local midnight of the date is -utc_offset_h / 24 of a UT day from 0 UT of the same date;
  // the window then spans -0.58..1.5 days, inside the -1..+1 day samples of A.2.2 but for the
  // last half day at UTC-12, where the quadratic extrapolates the sun's smooth motion.
  return rise_transit_set(input, true);
}

Vec3 sun_direction(double azimuth_deg, double elevation_deg) {
  const double azimuth = radians(azimuth_deg);
  const double elevation = radians(elevation_deg);
  return {std::cos(elevation) * std::sin(azimuth), std::cos(elevation) * std::cos(azimuth),
          std::sin(elevation)};
}

}  // namespace urbanray::sky
