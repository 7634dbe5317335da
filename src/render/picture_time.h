// When a picture is taken: reading --time, choosing the step of a run or of the scene's
// <time> that a time stands for, the default step when no time is given, and the sun's
// direction at a time (NREL SPA, sky/solar_position.h) for the scene's location.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "core/vec.h"
#include "scene/scene.h"
#include "sky/local_time.h"
#include "sky/simulation_period.h"

namespace urbanray::render {

// --time's text: ISO 8601 local time, "2003-07-30T12:00" or with its offset
// "2003-07-30T12:00+01:00"; without an offset, the scene's utc_offset_h (as <time> reads it).
// Throws InputError naming --time and the expected form.
sky::LocalDateTime parse_time_option(std::string_view text, const scene::Location& location);

// The local time of every step of a period (SimulationPeriod::step_time), in order.
std::vector<sky::LocalDateTime> period_step_times(const sky::SimulationPeriod& period);

// The step `time` stands for among `steps` (in time order, not empty): the one at that very
// time, else the nearest (the earlier of two equally near). A time before the first step or
// after the last throws InputError naming --time, `steps_name` ("the run's steps") and the
// first and last step's times.
std::size_t step_at_time(std::span<const sky::LocalDateTime> steps, const sky::LocalDateTime& time,
                         std::string_view steps_name);

// The step a picture shows when no --time is given: the first step at or after the sun's
// transit (local solar noon, SPA appendix A.2) on the first step's local date, so that the
// default picture is in daylight with short shadows; the last step when none is. `steps` in
// time order, not empty.
std::size_t default_step(std::span<const sky::LocalDateTime> steps,
                         const scene::Location& location);

// The unit vector toward the sun (x east, y north, z up; z <= 0 at night) at a local time,
// seen from the location: SPA's apparent (refracted) zenith and azimuth, as the forcing takes
// them (sky/forcing.h), for SolarInput's standard refraction conditions (1013.25 mbar, 15 C).
Vec3 sun_direction_at(const scene::Location& location, const sky::LocalDateTime& time);

}  // namespace urbanray::render
