#include "radiation/longwave_model.h"

#include <algorithm>

#include "core/physical_constants.h"
#include "materials/material_properties.h"

namespace urbanray::radiation {

LongwaveSky longwave_sky(const sky::ForcingStep& forcing, double ground_emissivity) {
  LongwaveSky sky;
  sky.sky_longwave_W_m2 = forcing.sky_longwave_W_m2;
  sky.beyond_domain_exitance_W_m2 =
      ground_emissivity * black_body_exitance_W_m2(forcing.air_temperature_C + 273.15) +
      (1.0 - ground_emissivity) * forcing.sky_longwave_W_m2;
  return sky;
}

LongwaveModel::LongwaveModel(const viewfactor::ViewFactorModel& view_factors,
                             const ElementSurfaces& surfaces,
                             simulation::Field<double> surface_temperature,
                             LongwaveSettings settings)
    : view_factors_(view_factors),
      surfaces_(surfaces),
      surface_temperature_(surface_temperature),
      settings_(settings) {}

void LongwaveModel::setup(simulation::Simulation& simulation) {
  const viewfactor::ViewFactors& vf = view_factors_.view_factors();
  solver_.emplace(surfaces_, vf.sky, vf.factors, settings_.exchange);
  incoming = simulation.state().add<double>(kIncomingLongwaveField);
  outgoing = simulation.state().add<double>("outgoing_longwave", "W/m2");
}

void LongwaveModel::step(simulation::Simulation& simulation, const simulation::StepContext& step) {
  simulation::FieldState& state = simulation.state();
  sky_ = longwave_sky(*step.forcing,
                      materials::material_properties(settings_.beyond_domain_ground).emissivity);
  const ExchangeResult result = solver_->solve(sky_, state.values(surface_temperature_),
                                               state.values(incoming), state.values(outgoing));
  max_iterations_ = std::max(max_iterations_, result.iterations);
  if (!result.converged) ++unconverged_steps_;
}

}  // namespace urbanray::radiation
