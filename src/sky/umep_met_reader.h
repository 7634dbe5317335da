// UMEP / SUEWS meteorological forcing files (the MetFile_*.txt that UMEP's SOLWEIG reads).
#pragma once

#include <filesystem>

#include "sky/weather_series.h"

namespace urbanray::sky {

// Reads a UMEP met file: one header line starting with '%', then one whitespace-separated row
// of 24 columns per hour:
//   iy id it imin Q* QH QE Qs Qf Wind RH Td press rain Kdn snow ldown fcld wuh xsmd lai_hr
//   Kdiff Kdir Wd
// (year, day of year, hour 0-23, minute; Td is the air temperature in C; -999 is missing).
// The file carries no location: `utc_offset_h` is the site's, its local standard time being
// the file's; latitude, longitude and elevation are left unknown.
//
// What is taken, and how (see the .cpp for the evidence):
// - Row hour `it` labels the hour that begins then, [it, it+1): it becomes the EPW-style
//   hour it+1 of the same day ((it, it+1]), minute 0. The imin column is not a time of its
//   own in hourly files and is checked (0-59) but not used.
// - Kdn -> global horizontal, Kdiff -> diffuse horizontal, Kdir -> direct NORMAL irradiance,
//   ldown -> sky longwave, all W/m2; Td -> air temperature C; RH %; press kPa -> Pa; Wind m/s;
//   Wd deg. The flux columns (Q*, QH, QE, Qs, Qf), rain, snow, fcld, wuh, xsmd and lai_hr
//   are parsed as numbers but not kept.
// Only hourly files are read. Throws InputError naming file:line:column as read_epw does.
WeatherSeries read_umep_met(const std::filesystem::path& path, double utc_offset_h);

}  // namespace urbanray::sky
