// The daily air-temperature cycle of the synthetic clear-sky weather: from the day's minimum
// and maximum and the hours at which they occur.
#pragma once

namespace urbanray::sky {

// Defaults follow the ASHRAE Handbook - Fundamentals daily temperature range profile
// (2009, ch. 14, Table 6), whose minimum falls at 05 h and maximum at 14-15 h solar time.
struct DailyTemperatureCycle {
  double min_C = 15.0;
  double max_C = 25.0;
  double hour_of_min = 5.0;   // local hour of the minimum, near sunrise
  double hour_of_max = 15.0;  // local hour of the maximum, mid afternoon
};

// Throws InputError (no location: the scene reader adds it) unless min_C <= max_C, both hours
// lie in [0, 24) and the minimum comes before the maximum within the day.
void validate(const DailyTemperatureCycle& cycle);

// Air temperature in C at a local hour of the day (any real number: it is taken modulo 24, so
// the cycle repeats and is continuous through midnight).
// Shape: the sinusoidal daily cycle (Campbell, G. S. & Norman, J. M. (1998), An Introduction to
// Environmental Biophysics, 2nd ed., Springer, section 2.2) split into two half-cosines so that
// the extremes fall at the stated hours:
//   rising, t_min <= t <= t_max:   T = Tmin + (Tmax - Tmin) (1 - cos(pi (t - t_min) / (t_max -
//   t_min))) / 2 falling, t_max <= t <= t_min + 24: T = Tmax - (Tmax - Tmin) (1 - cos(pi (t -
//   t_max) / (t_min + 24 - t_max))) / 2
// Both halves have zero slope at the extremes, so T is smooth there too; with t_max - t_min
// = 12 h it is exactly a sinusoid.
double air_temperature_C(const DailyTemperatureCycle& cycle, double hour_of_day);

}  // namespace urbanray::sky
