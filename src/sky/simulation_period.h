// The span of local standard time a simulation covers, cut into equal steps (a scene's
// <time start=... end=... step_min=...>).
#pragma once

#include <cstddef>

#include "core/file_location.h"
#include "sky/local_time.h"

namespace urbanray::sky {

struct SimulationPeriod {
  LocalDateTime start;  // first step
  LocalDateTime end;    // last step, when it falls on the step grid; never passed
  double step_min = 60.0;
  FileLocation where;

  // Steps start, start + step, ... up to and including end: floor((end - start) / step) + 1.
  std::size_t step_count() const;
  // The local time of step i (0-based), in start's UTC offset.
  LocalDateTime step_time(std::size_t step) const;
};

// Seconds from a to b, each taken in its own UTC offset (b - a).
double seconds_between(const LocalDateTime& a, const LocalDateTime& b);

}  // namespace urbanray::sky
