// The longwave model: sky, surface emission and exchange between surfaces on every element
// each step (longwave.h), from the surface temperatures the energy balance left at the end of
// the previous step (the exchange lags the balance by one step; within a step the balance
// solves each element's own emission eps sigma T^4 to convergence).
#pragma once

#include <optional>

#include "materials/material_catalog.h"
#include "radiation/element_surfaces.h"
#include "radiation/longwave.h"
#include "simulation/field_descriptor.h"
#include "simulation/model.h"
#include "simulation/simulation.h"
#include "viewfactor/view_factor_model.h"

namespace urbanray::radiation {

// The field the model publishes (simulation/field_descriptor.h).
inline constexpr simulation::FieldDescriptor kIncomingLongwaveField =
    simulation::element_field("incoming_longwave", "W/m2", "incoming longwave", "longwave",
                              "longwave arriving from the sky and from other surfaces");

struct LongwaveSettings {
  ExchangeSettings exchange;
  materials::MaterialId beyond_domain_ground;  // the open ground beyond the domain
};

class LongwaveModel final : public simulation::Model {
 public:
  // surface_temperature: a field registered by whoever assembles the pipeline and updated by
  // the energy balance. The view-factor model and surfaces must outlive the model.
  LongwaveModel(const viewfactor::ViewFactorModel& view_factors, const ElementSurfaces& surfaces,
                simulation::Field<double> surface_temperature, LongwaveSettings settings);

  std::string_view name() const override { return "longwave"; }
  void setup(simulation::Simulation& simulation) override;
  void step(simulation::Simulation& simulation, const simulation::StepContext& step) override;

  // This step's sky longwave and the exitance of the ground beyond the domain (for sensors).
  const LongwaveSky& sky() const { return sky_; }
  int max_iterations() const { return max_iterations_; }
  int unconverged_steps() const { return unconverged_steps_; }

  simulation::Field<double> incoming;  // L_in, W/m2
  simulation::Field<double> outgoing;  // J = emitted + reflected, W/m2

 private:
  const viewfactor::ViewFactorModel& view_factors_;
  const ElementSurfaces& surfaces_;
  simulation::Field<double> surface_temperature_;
  LongwaveSettings settings_;
  std::optional<LongwaveSolver> solver_;
  LongwaveSky sky_;
  int max_iterations_ = 0;
  int unconverged_steps_ = 0;
};

// The longwave sky of one step: the sky's downwelling longwave, and the open ground beyond the
// domain at air temperature.
LongwaveSky longwave_sky(const sky::ForcingStep& forcing, double ground_emissivity);

}  // namespace urbanray::radiation
