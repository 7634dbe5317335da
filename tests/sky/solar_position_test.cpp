#include "sky/solar_position.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/input_error.h"

namespace urbanray::sky {
namespace {

// A published value given to `decimals` places: ours must round to it (within half a unit of
// the last digit).
#define EXPECT_ROUNDS_TO(value, published, decimals) \
  EXPECT_NEAR(value, published, 0.5 * std::pow(10.0, -(decimals)) * (1.0 + 1e-9))

// Reda & Andreas (2004), the worked example of Table A5.1 / section 4.
SolarInput spa_example() {
  SolarInput input;
  input.time = parse_local_date_time("2003-10-17T12:30:30-07:00");
  input.latitude_deg = 39.742476;
  input.longitude_deg = -105.1786;
  input.elevation_m = 1830.14;
  input.pressure_mbar = 820.0;
  input.temperature_C = 11.0;
  input.delta_t_s = 67.0;
  input.delta_ut1_s = 0.0;
  input.slope_deg = 30.0;
  input.azimuth_rotation_deg = -10.0;
  input.atmospheric_refraction_deg = 0.5667;
  return input;
}

SolarInput site(double latitude_deg, double longitude_deg, const char* time) {
  SolarInput input;
  input.latitude_deg = latitude_deg;
  input.longitude_deg = longitude_deg;
  input.time = parse_local_date_time(time);
  return input;
}

// input moved to `hours` after local midnight of its date.
SolarInput at_local_hours(SolarInput input, double hours) {
  input.time = local_midnight_plus(input.time, hours * 3600.0);
  return input;
}

// Clock time rounded to the second, "hh:mm:ss".
std::string clock(double hours) {
  const long seconds = std::lround(hours * 3600.0);
  char text[64];
  std::snprintf(text, sizeof text, "%02ld:%02ld:%02ld", seconds / 3600, seconds / 60 % 60,
                seconds % 60);
  return text;
}

double angle_difference_deg(double a, double b) { return std::remainder(a - b, 360.0); }

TEST(SolarPosition, PaperExampleFinalValues) {
  const SolarPosition p = solar_position(spa_example());
  EXPECT_ROUNDS_TO(p.elevation_no_refraction_deg, 39.872046, 6);  // e0
  EXPECT_ROUNDS_TO(p.zenith_deg, 50.127954, 6);                   // 90 - e0
  EXPECT_ROUNDS_TO(p.refraction_correction_deg, 0.016332, 6);     // Δe
  EXPECT_ROUNDS_TO(p.apparent_elevation_deg, 39.888378, 6);       // e
  EXPECT_ROUNDS_TO(p.apparent_zenith_deg, 50.11162, 5);           // θ
  EXPECT_ROUNDS_TO(p.astronomical_azimuth_deg, 14.340241, 6);     // Γ
  EXPECT_ROUNDS_TO(p.azimuth_deg, 194.340241, 6);                 // Φ (194.34024)
  EXPECT_ROUNDS_TO(p.incidence_deg, 25.18700, 5);                 // I
  // The paper gives E = 14.641503 min; eq. A1-A2 on the paper's own α, Δψ and ε give
  // 14.641511 (the 2e-6° of α by which its H = 11.105900 also differs from ν + σ - α): 8e-6
  // min, half a millisecond, far inside the algorithm's uncertainty.
  EXPECT_NEAR(p.equation_of_time_min, 14.641503, 1e-5);
}

TEST(SolarPosition, PaperExampleIntermediateValues) {
  const SolarPosition p = solar_position(spa_example());
  EXPECT_ROUNDS_TO(p.julian_day, 2452930.312847, 6);
  EXPECT_ROUNDS_TO(p.heliocentric_longitude_deg, 24.0182616917, 10);   // L
  EXPECT_ROUNDS_TO(p.heliocentric_latitude_deg, -0.0001011219, 10);    // B
  EXPECT_ROUNDS_TO(p.earth_radius_vector_au, 0.9965422974, 10);        // R
  EXPECT_ROUNDS_TO(p.geocentric_longitude_deg, 204.0182616917, 10);    // Θ
  EXPECT_ROUNDS_TO(p.geocentric_latitude_deg, 0.0001011219, 10);       // β
  EXPECT_ROUNDS_TO(p.nutation_longitude_deg, -0.00399840, 8);          // Δψ
  EXPECT_ROUNDS_TO(p.nutation_obliquity_deg, 0.00166657, 8);           // Δε
  EXPECT_ROUNDS_TO(p.true_obliquity_deg, 23.440465, 6);                // ε
  EXPECT_ROUNDS_TO(p.aberration_correction_deg, -0.005711, 6);         // Δτ
  EXPECT_ROUNDS_TO(p.apparent_sun_longitude_deg, 204.0085519281, 10);  // λ
  EXPECT_ROUNDS_TO(p.apparent_sidereal_time_deg, 318.5119, 4);         // ν
  EXPECT_ROUNDS_TO(p.geocentric_right_ascension_deg, 202.22741, 5);    // α
  EXPECT_ROUNDS_TO(p.geocentric_declination_deg, -9.31434, 5);         // δ
  // H: the paper prints 11.105900; ν + σ - α from its own values is 11.105902 (as the SPA
  // reference program prints), so we hold 2.5e-6.
  EXPECT_NEAR(p.observer_hour_angle_deg, 11.105900, 2.5e-6);
  EXPECT_NEAR(p.observer_hour_angle_deg,
              p.apparent_sidereal_time_deg - 105.1786 - p.geocentric_right_ascension_deg, 1e-9);
  EXPECT_ROUNDS_TO(p.equatorial_horizontal_parallax_deg, 0.002451, 6);  // ξ
  EXPECT_ROUNDS_TO(p.parallax_right_ascension_deg, -0.000369, 6);       // Δα
  EXPECT_ROUNDS_TO(p.topocentric_right_ascension_deg, 202.22704, 5);    // α'
  EXPECT_ROUNDS_TO(p.topocentric_declination_deg, -9.316179, 6);        // δ'
  // H' = H - Δα (eq. 40): 11.105900 + 0.000369 = 11.106269 from the paper's values.
  EXPECT_NEAR(p.topocentric_hour_angle_deg, 11.106269, 2.5e-6);
  EXPECT_NEAR(p.topocentric_hour_angle_deg,
              p.observer_hour_angle_deg - p.parallax_right_ascension_deg, 1e-12);
  EXPECT_DOUBLE_EQ(p.delta_t_s, 67.0);
}

TEST(SolarPosition, PaperExampleSunriseAndSunset) {
  const SunTimes times = sun_times_spa_ut_day(spa_example());
  ASSERT_EQ(times.kind, DayKind::normal);
  ASSERT_TRUE(times.sunrise_h && times.sunset_h);
  EXPECT_EQ(clock(*times.sunrise_h), "06:12:43");
  EXPECT_EQ(clock(*times.sunset_h), "17:20:19");
  // Transit: local mean noon shifted by the zone-meridian offset and the equation of time,
  // 12:00 + 4 min/° (-105° - (-105.1786°)) - 14.64 min = 11:46:04.4 (the equation of time
  // changes by < 0.5 s over the morning).
  const double expected_transit_h = 12.0 + 4.0 * (-105.0 + 105.1786) / 60.0 - 14.641503 / 60.0;
  EXPECT_NEAR(times.transit_h, expected_transit_h, 1.0 / 3600.0);
}

TEST(SolarPosition, LocalDayEventsOfThePaperExample) {
  // The paper's sunset (17:20:19) is that of 00:20 UT on the 17th, i.e. of 2003-10-16 local;
  // sun_times gives 2003-10-17's, ~1.5 min earlier as the days shorten in October at 39.7 N.
  // Sunrise and transit fall in the same UT day either way.
  const SolarInput example = spa_example();
  const SunTimes paper = sun_times_spa_ut_day(example);
  const SunTimes local = sun_times(example);
  ASSERT_EQ(local.kind, DayKind::normal);
  EXPECT_NEAR(*local.sunrise_h, *paper.sunrise_h, 1e-9);
  EXPECT_NEAR(local.transit_h, paper.transit_h, 1e-9);
  EXPECT_LT(*local.sunset_h, *paper.sunset_h - 1.0 / 60.0);
  EXPECT_GT(*local.sunset_h, *paper.sunset_h - 2.0 / 60.0);
  // At each event the sun's centre is at h0' = -0.8333° (less 0.0024° of parallax).
  for (const double event_h : {*local.sunrise_h, *local.sunset_h}) {
    EXPECT_NEAR(solar_position(at_local_hours(example, event_h)).elevation_no_refraction_deg,
                -0.8333, 0.01)
        << event_h;
  }
}

TEST(SolarPosition, DefaultDeltaTIsEspenakMeeus) {
  SolarInput input = spa_example();
  input.delta_t_s.reset();
  const SolarPosition p = solar_position(input);
  EXPECT_GT(p.delta_t_s, 64.3);
  EXPECT_LT(p.delta_t_s, 64.8);
  // 3 s less ΔT moves the sun by ~0.0003°: still within the paper's uncertainty.
  EXPECT_NEAR(p.apparent_zenith_deg, 50.11162, 3e-4);
}

TEST(SolarPosition, RefractionIsOffBelowTheSunsDiscAndZeroPressureRemovesIt) {
  SolarInput input = spa_example();
  input.pressure_mbar = 1.0;  // almost no air
  const SolarPosition thin = solar_position(input);
  EXPECT_LT(thin.refraction_correction_deg, 0.016332 / 800.0);
  // Local midnight in Golden, Colorado, in October: the sun is far below the horizon.
  const SolarPosition night = solar_position(at_local_hours(spa_example(), 0.0));
  EXPECT_LT(night.elevation_no_refraction_deg, -30.0);
  EXPECT_EQ(night.refraction_correction_deg, 0.0);
  EXPECT_EQ(night.apparent_zenith_deg, night.zenith_deg);
}

TEST(SolarPosition, IncidenceOnAHorizontalSurfaceIsTheZenithAngle) {
  SolarInput input = spa_example();
  input.slope_deg = 0.0;
  const SolarPosition p = solar_position(input);
  EXPECT_NEAR(p.incidence_deg, p.apparent_zenith_deg, 1e-9);
  // A wall facing the sun's azimuth exactly: incidence = elevation.
  input.slope_deg = 90.0;
  input.azimuth_rotation_deg = p.astronomical_azimuth_deg;
  EXPECT_NEAR(solar_position(input).incidence_deg, p.apparent_elevation_deg, 1e-9);
}

TEST(SolarPosition, SouthernHemisphereSunIsDueNorthAtTransit) {
  // Sydney (33.8688 S, 151.2093 E, UTC+10) at both solstices: the sun culminates in the
  // north at elevation 90 - |φ - δ'|.
  for (const char* date : {"2024-06-21T00:00:00+10:00", "2024-12-21T00:00:00+10:00"}) {
    const SolarInput day = site(-33.8688, 151.2093, date);
    const SunTimes times = sun_times(day);
    ASSERT_EQ(times.kind, DayKind::normal) << date;
    const SolarPosition p = solar_position(at_local_hours(day, times.transit_h));
    // Transit is found to ~1 s, in which the azimuth moves < 0.03° at these elevations.
    EXPECT_LT(std::fabs(angle_difference_deg(p.azimuth_deg, 0.0)), 0.05) << date;
    const double culmination_deg =
        90.0 - std::fabs(day.latitude_deg - p.topocentric_declination_deg);
    EXPECT_NEAR(p.elevation_no_refraction_deg, culmination_deg, 1e-3) << date;
    // Morning sun in the east, afternoon sun in the west.
    EXPECT_LT(solar_position(at_local_hours(day, times.transit_h - 2.0)).azimuth_deg, 90.0);
    EXPECT_GT(solar_position(at_local_hours(day, times.transit_h + 2.0)).azimuth_deg, 270.0);
  }
  // Midwinter (June) noon is low, midsummer (December) noon high: 90 - 33.87 -/+ 23.44.
  const auto noon_elevation = [](const char* date) {
    const SolarInput day = site(-33.8688, 151.2093, date);
    return solar_position(at_local_hours(day, sun_times(day).transit_h))
        .elevation_no_refraction_deg;
  };
  EXPECT_NEAR(noon_elevation("2024-06-21T00:00:00+10:00"), 90.0 - 33.8688 - 23.44, 0.05);
  EXPECT_NEAR(noon_elevation("2024-12-21T00:00:00+10:00"), 90.0 - 33.8688 + 23.44, 0.05);
}

TEST(SolarPosition, PolarDayHasNoSunsetAndTheSunStaysUp) {
  // Tromsø (69.65 N, 18.96 E, UTC+2 in summer) at the June solstice: midnight sun.
  const SolarInput day = site(69.65, 18.96, "2024-06-21T00:00:00+02:00");
  const SunTimes times = sun_times(day);
  EXPECT_EQ(times.kind, DayKind::polar_day);
  EXPECT_FALSE(times.sunrise_h.has_value());
  EXPECT_FALSE(times.sunset_h.has_value());
  // Lowest at lower culmination, 12 h from transit: 23.44 - (90 - 69.65) = 3.1° up.
  const SolarPosition lowest = solar_position(at_local_hours(day, times.transit_h + 12.0));
  EXPECT_NEAR(lowest.elevation_no_refraction_deg, 23.44 - (90.0 - 69.65), 0.1);
  for (double hours = 0.0; hours < 24.0; hours += 0.5) {
    EXPECT_GT(solar_position(at_local_hours(day, hours)).apparent_elevation_deg, 0.0) << hours;
  }
}

TEST(SolarPosition, PolarNightHasNoSunriseAndTheSunStaysDown) {
  // Tromsø at the December solstice (UTC+1): the noon sun is 90 - 69.65 - 23.44 = -3.1°.
  const SolarInput day = site(69.65, 18.96, "2024-12-21T00:00:00+01:00");
  const SunTimes times = sun_times(day);
  EXPECT_EQ(times.kind, DayKind::polar_night);
  EXPECT_FALSE(times.sunrise_h.has_value());
  EXPECT_FALSE(times.sunset_h.has_value());
  const SolarPosition noon = solar_position(at_local_hours(day, times.transit_h));
  EXPECT_NEAR(noon.elevation_no_refraction_deg, 90.0 - 69.65 - 23.44, 0.1);
  for (double hours = 0.0; hours < 24.0; hours += 0.5) {
    const SolarPosition p = solar_position(at_local_hours(day, hours));
    // The upper limb (0.27° above the centre) stays below the refracted horizon.
    EXPECT_LT(p.apparent_elevation_deg + 0.26667, 0.0) << hours;
  }
}

TEST(SolarPosition, TransitNearTheDateLineFollowsTheEquationOfTime) {
  // Suva, Fiji (18.14 S, 178.44 E, UTC+12) and a Samoa-like site (13.83 S, 171.8 W, UTC-11):
  // transit is local noon, shifted 4 min per degree between the zone meridian and the site,
  // less the equation of time. The paper's day starts at 0 UT, which here is near local noon,
  // so the equation of time (taken at local noon) is within 0.1 min of the transit's.
  struct Site {
    double latitude_deg, longitude_deg;
    const char* time;
  };
  for (const Site& s : {Site{-18.14, 178.44, "2024-07-15T12:00:00+12:00"},
                        Site{-18.14, 178.44, "2024-11-03T12:00:00+12:00"},
                        Site{-13.83, -171.8, "2024-07-15T12:00:00-11:00"},
                        Site{-13.83, -171.8, "2024-02-11T12:00:00-11:00"}}) {
    const SolarInput noon = site(s.latitude_deg, s.longitude_deg, s.time);
    const SolarPosition p = solar_position(noon);
    const SunTimes times = sun_times(noon);
    const double zone_meridian_deg = 15.0 * noon.time.utc_offset_h;
    const double expected_h =
        12.0 + 4.0 * (zone_meridian_deg - s.longitude_deg) / 60.0 - p.equation_of_time_min / 60.0;
    EXPECT_NEAR(times.transit_h, expected_h, 0.1 / 60.0) << s.time;
    ASSERT_TRUE(times.sunrise_h && times.sunset_h) << s.time;
    // Sunrise and sunset straddle transit symmetrically (declination drifts < 0.4°/day).
    EXPECT_NEAR((*times.sunrise_h + *times.sunset_h) / 2.0, times.transit_h, 1.0 / 60.0) << s.time;
    // And the sun's centre sits at h0' = -0.8333° then, on this local date.
    for (const double event_h : {*times.sunrise_h, *times.sunset_h}) {
      const SolarPosition at_event = solar_position(at_local_hours(noon, event_h));
      EXPECT_NEAR(at_event.elevation_no_refraction_deg, -0.8333, 0.01) << s.time << " " << event_h;
    }
  }
}

TEST(SolarPosition, LeapDay) {
  // 2024-02-29 lies between Feb 28 and Mar 1: the declination climbs ~0.38°/day near the
  // March equinox, so Feb 29's is the mean of its neighbours' (second difference ~1e-3°).
  const auto declination = [](const char* time) {
    SolarInput input = site(48.8566, 2.3522, time);  // Paris
    return solar_position(input).geocentric_declination_deg;
  };
  const double feb28 = declination("2024-02-28T12:00:00+01:00");
  const double feb29 = declination("2024-02-29T12:00:00+01:00");
  const double mar01 = declination("2024-03-01T12:00:00+01:00");
  EXPECT_GT(feb29, feb28 + 0.3);
  EXPECT_LT(feb29, mar01 - 0.3);
  EXPECT_NEAR(feb29, (feb28 + mar01) / 2.0, 2e-3);
  // The March equinox 2024 was at 03:06 UT on 2024-03-20 (USNO): the apparent longitude is
  // 0° then; a day lost or gained at the leap day would put it ~1° off.
  const SolarPosition equinox = solar_position(site(0.0, 0.0, "2024-03-20T03:06:00Z"));
  EXPECT_LT(std::fabs(angle_difference_deg(equinox.apparent_sun_longitude_deg, 0.0)), 0.001);
  EXPECT_NEAR(equinox.geocentric_declination_deg, 0.0, 0.001);
  const SolarInput paris = site(48.8566, 2.3522, "2024-02-29T00:00:00+01:00");
  const SunTimes times = sun_times(paris);
  ASSERT_TRUE(times.sunrise_h && times.sunset_h);
  // Day length at 48.86 N with Feb 29's declination: 2/15 acos((sin h0' - sin φ sin δ) /
  // (cos φ cos δ)) hours (the declination changes by 0.2° over the day: ~1.5 min).
  const double phi = 48.8566 * M_PI / 180.0;
  const double delta = feb29 * M_PI / 180.0;
  const double h0 = -0.8333 * M_PI / 180.0;
  const double day_h = 2.0 / 15.0 * 180.0 / M_PI *
                       std::acos((std::sin(h0) - std::sin(phi) * std::sin(delta)) /
                                 (std::cos(phi) * std::cos(delta)));
  EXPECT_NEAR(*times.sunset_h - *times.sunrise_h, day_h, 0.03);
}

TEST(SolarPosition, SunDirectionIsAUnitVectorInTheWorldFrame) {
  const auto expect_vec = [](Vec3 v, Vec3 expected) {
    EXPECT_NEAR(v.x, expected.x, 1e-12);
    EXPECT_NEAR(v.y, expected.y, 1e-12);
    EXPECT_NEAR(v.z, expected.z, 1e-12);
  };
  expect_vec(sun_direction(0.0, 0.0), {0.0, 1.0, 0.0});     // north
  expect_vec(sun_direction(90.0, 0.0), {1.0, 0.0, 0.0});    // east
  expect_vec(sun_direction(180.0, 0.0), {0.0, -1.0, 0.0});  // south
  expect_vec(sun_direction(270.0, 0.0), {-1.0, 0.0, 0.0});  // west
  expect_vec(sun_direction(123.0, 90.0), {0.0, 0.0, 1.0});  // zenith
  const SolarPosition p = solar_position(spa_example());
  const Vec3 d = sun_direction(p.azimuth_deg, p.apparent_elevation_deg);
  EXPECT_NEAR(length(d), 1.0, 1e-12);
  EXPECT_NEAR(std::asin(d.z) * 180.0 / M_PI, 39.888378, 1e-6);
  EXPECT_LT(d.x, 0.0);  // azimuth 194°: a little west of south
  EXPECT_LT(d.y, 0.0);
}

TEST(SolarPosition, RejectsOutOfRangeInputsNamingThem) {
  const auto message = [](auto change) {
    SolarInput input = spa_example();
    change(input);
    try {
      solar_position(input);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_NE(message([](SolarInput& i) {
              i.latitude_deg = 91.0;
            }).find("latitude 91: out of range; expected -90..90 degrees"),
            std::string::npos);
  EXPECT_NE(message([](SolarInput& i) { i.longitude_deg = 200.0; }).find("longitude 200"),
            std::string::npos);
  EXPECT_NE(message([](SolarInput& i) { i.pressure_mbar = 82000.0; }).find("pressure 82000"),
            std::string::npos);
  EXPECT_NE(message([](SolarInput& i) { i.temperature_C = 284.0; }).find("temperature 284"),
            std::string::npos);
  EXPECT_NE(message([](SolarInput& i) { i.slope_deg = -5.0; }).find("slope -5"), std::string::npos);
  EXPECT_NE(message([](SolarInput& i) { i.time.month = 13; }).find("month 13"), std::string::npos);
}

}  // namespace
}  // namespace urbanray::sky
