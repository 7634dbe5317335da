// The sun's position seen from a site: the NREL Solar Position Algorithm (I. Reda and
// A. Andreas, "Solar Position Algorithm for Solar Radiation Applications", NREL/TP-560-34302,
// 2003, revised 2008; Solar Energy 76 (2004) 577-589), written from the paper. Stated
// uncertainty ±0.0003° in zenith and azimuth for the years -2000..6000. Equation numbers below
// are the paper's (section 3, appendix A.1 equation of time, A.2 sunrise, transit, sunset).
#pragma once

#include <optional>

#include "core/vec.h"
#include "sky/local_time.h"

namespace urbanray::sky {

struct SolarInput {
  LocalDateTime time;              // local time with its UTC offset
  double latitude_deg = 0.0;       // geographic, north positive, -90..90
  double longitude_deg = 0.0;      // east positive, -180..180
  double elevation_m = 0.0;        // above mean sea level
  double pressure_mbar = 1013.25;  // annual mean local pressure, for refraction
  double temperature_C = 15.0;     // annual mean local temperature, for refraction
  // TT - UT in seconds; when empty, Espenak & Meeus (2006) for the date (sky/delta_t.h).
  std::optional<double> delta_t_s;
  double delta_ut1_s = 0.0;  // UT1 - UTC, |ΔUT1| < 0.9 s (IERS bulletins)
  double slope_deg = 0.0;    // surface tilt from horizontal, for the incidence angle
  // Surface azimuth rotation γ: the horizontal projection of the surface normal measured from
  // SOUTH, positive toward west (the paper's convention: -10 faces 10° east of south).
  double azimuth_rotation_deg = 0.0;
  double atmospheric_refraction_deg = 0.5667;  // refraction at sunrise/sunset (eq. 41 note)
};

// Every quantity of the paper's worked example, so each step can be checked.
struct SolarPosition {
  double julian_day = 0.0;                          // JD (UT), eq. 4
  double julian_ephemeris_day = 0.0;                // JDE, eq. 5
  double julian_century = 0.0;                      // JC, eq. 6
  double julian_ephemeris_century = 0.0;            // JCE, eq. 7
  double julian_ephemeris_millennium = 0.0;         // JME, eq. 8
  double delta_t_s = 0.0;                           // the ΔT used
  double heliocentric_longitude_deg = 0.0;          // L, eq. 9-12
  double heliocentric_latitude_deg = 0.0;           // B
  double earth_radius_vector_au = 0.0;              // R
  double geocentric_longitude_deg = 0.0;            // Θ, eq. 13
  double geocentric_latitude_deg = 0.0;             // β, eq. 14
  double nutation_longitude_deg = 0.0;              // Δψ, eq. 20
  double nutation_obliquity_deg = 0.0;              // Δε, eq. 21
  double true_obliquity_deg = 0.0;                  // ε, eq. 24
  double aberration_correction_deg = 0.0;           // Δτ, eq. 25
  double apparent_sun_longitude_deg = 0.0;          // λ, eq. 26
  double apparent_sidereal_time_deg = 0.0;          // ν, eq. 29 (at Greenwich)
  double geocentric_right_ascension_deg = 0.0;      // α, eq. 30
  double geocentric_declination_deg = 0.0;          // δ, eq. 31
  double observer_hour_angle_deg = 0.0;             // H, eq. 32
  double equatorial_horizontal_parallax_deg = 0.0;  // ξ, eq. 33
  double parallax_right_ascension_deg = 0.0;        // Δα, eq. 37
  double topocentric_right_ascension_deg = 0.0;     // α', eq. 38
  double topocentric_declination_deg = 0.0;         // δ', eq. 39
  double topocentric_hour_angle_deg = 0.0;          // H', eq. 40
  double elevation_no_refraction_deg = 0.0;         // e0, eq. 41
  double refraction_correction_deg = 0.0;           // Δe, eq. 42
  double apparent_elevation_deg = 0.0;              // e, eq. 43
  double zenith_deg = 0.0;                          // 90 - e0: topocentric, without refraction
  double apparent_zenith_deg = 0.0;       // θ = 90 - e, eq. 44: the paper's topocentric zenith
  double astronomical_azimuth_deg = 0.0;  // Γ, eq. 45: from south, westward
  double azimuth_deg = 0.0;               // Φ, eq. 46: clockwise from north, 0..360
  double incidence_deg = 0.0;             // I, eq. 47: on the surface of SolarInput
  double equation_of_time_min = 0.0;      // E, eq. A.1 (apparent - mean solar time)
};

// Throws urbanray::InputError when an input is out of its physical range.
void validate(const SolarInput& input);

// The sun's position at input.time (validates input first).
SolarPosition solar_position(const SolarInput& input);

enum class DayKind {
  normal,       // the sun rises and sets
  polar_day,    // the sun stays above the horizon all day (midnight sun): no sunrise or sunset
  polar_night,  // the sun stays below the horizon all day: no sunrise or sunset
};

// Sunrise, sun transit and sunset (appendix A.2) as local clock hours in input.time's UTC
// offset. Sunrise and sunset are when the sun's upper limb touches the refracted horizon
// (h0' = -(0.26667° + atmospheric_refraction_deg), -0.8333° by default).
struct SunTimes {
  DayKind kind = DayKind::normal;
  std::optional<double> sunrise_h;  // empty in polar day and polar night
  double transit_h = 0.0;           // the sun crosses the local meridian
  std::optional<double> sunset_h;   // empty in polar day and polar night
};

// The events of input.time's LOCAL calendar date: hours from its local midnight (0..24; a
// sunset just after midnight can read 24.01). A.2's procedure with each event taken in the
// local day instead of the UT day.
SunTimes sun_times(const SolarInput& input);

// A.2 exactly as the paper (and its reference program) does it: the events of the UT date of
// input.time's calendar date, each given as a local clock time of day (0..24). Far from
// Greenwich an event may then belong to the neighbouring local date (the paper's example: its
// sunset 17:20:19 is that of 2003-10-16 local, 00:20 UT on the 17th; 2003-10-17's is
// 17:18:5x), off by the day-to-day drift (< 2 min). Kept to check the paper's example.
SunTimes sun_times_spa_ut_day(const SolarInput& input);

// Unit vector toward the sun in the world frame (x east, y north, z up) from its azimuth
// (clockwise from north) and elevation.
Vec3 sun_direction(double azimuth_deg, double elevation_deg);

}  // namespace urbanray::sky
