// The forcing of a run: the sun and weather of every step of the scene's <time> (sky/forcing.h)
// with spin-up days in front, so that results do not depend on the initial temperatures, and
// cut short after a chosen step when a picture needs no more.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/run_options.h"
#include "scene/scene.h"
#include "sky/forcing.h"

namespace urbanray::pipeline {

// The first day's steps repeated spin_up_days times, then every step of the period.
// first_day_steps: how many steps the first day has (the steps before start + 24 h, all of
// them for a shorter period).
std::vector<sky::ForcingStep> with_spin_up(const std::vector<sky::ForcingStep>& period,
                                           std::size_t first_day_steps, int spin_up_days);

struct RunForcing {
  std::vector<sky::ForcingStep> steps;  // spin-up, then the period (up to last_period_step)
  std::size_t spin_up_steps = 0;
  double step_s = 0.0;
  // Given, or when the run stops early the whole forcing's mean air temperature (which
  // the energy balance would take by default), so that the early stop changes nothing.
  std::optional<double> deep_soil_temperature_K;
};

// The scene's period under the options' weather (else the scene's), with the spin-up; throws
// InputError (naming the scene file) when the scene has no <time> or no weather, or the
// spin-up is negative. Warnings (a weather file's site far from the scene's) are appended.
RunForcing run_forcing(const scene::Scene& scene, const RunOptions& options,
                       std::vector<std::string>& warnings);

}  // namespace urbanray::pipeline
