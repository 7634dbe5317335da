// The shortwave model: direct, diffuse (isotropic or Perez sky through the Tregenza bins)
// and reflected shortwave on every element each step (shortwave.h), after the view factors.
#pragma once

#include <cstdint>
#include <optional>

#include "core/physics_settings.h"
#include "materials/material_catalog.h"
#include "radiation/element_surfaces.h"
#include "radiation/shortwave.h"
#include "radiation/sky_patch_radiance.h"
#include "simulation/field_descriptor.h"
#include "simulation/model.h"
#include "simulation/simulation.h"
#include "sky/perez_sky.h"
#include "viewfactor/view_factor_model.h"

namespace urbanray::radiation {

// The fields the model publishes (simulation/field_descriptor.h), W/m2 of element area.
inline constexpr simulation::FieldDescriptor kAbsorbedShortwaveField =
    simulation::element_field("absorbed_shortwave", "W/m2", "absorbed shortwave", "shortwave",
                              "shortwave absorbed by the element: direct, diffuse sky and "
                              "reflected, less what it reflects and transmits");
inline constexpr simulation::FieldDescriptor kReflectedShortwaveField = simulation::element_field(
    "reflected_shortwave", "W/m2", "reflected shortwave", "reflected_shortwave",
    "shortwave arriving from other surfaces: their diffuse reflection and the sun "
    "mirrored onto the element by glass");
inline constexpr simulation::FieldDescriptor kMirroredShortwaveField = simulation::element_field(
    "mirrored_shortwave", "W/m2", "mirrored shortwave", "mirrored_shortwave",
    "the direct beam the element sends on as a mirror (its specular share; 0 for "
    "diffuse materials)");
inline constexpr simulation::FieldDescriptor kTransmittedShortwaveField = simulation::element_field(
    "transmitted_shortwave", "W/m2", "transmitted shortwave", "transmitted_shortwave",
    "shortwave transmitted through glazing into the building");

struct ShortwaveSettings {
  DiffuseSky sky = kDefaultPhysics.sky;
  ExchangeSettings exchange;
  // The material of the open ground beyond the domain (the scene's ground material).
  materials::MaterialId beyond_domain_ground;
};

class ShortwaveModel final : public simulation::Model {
 public:
  // The view-factor model must run before this one; it and `surfaces` (of its elements)
  // must outlive the model.
  ShortwaveModel(const viewfactor::ViewFactorModel& view_factors, const ElementSurfaces& surfaces,
                 ShortwaveSettings settings);

  std::string_view name() const override { return "shortwave"; }
  void setup(simulation::Simulation& simulation) override;
  void step(simulation::Simulation& simulation, const simulation::StepContext& step) override;

  // This step's sun and sky (for sensors).
  const ShortwaveSky& sky() const { return sky_; }
  int max_iterations() const { return max_iterations_; }
  // Steps whose reflections stopped at the iteration cap before reaching the tolerance.
  int unconverged_steps() const { return unconverged_steps_; }
  const ShortwaveSettings& settings() const { return settings_; }

  // Incident shortwave, W/m2 of element area: from the sun, from the sky, from surfaces.
  simulation::Field<double> direct;
  simulation::Field<double> diffuse;
  simulation::Field<double> reflected;
  simulation::Field<double> absorbed;
  simulation::Field<double> outgoing;     // reflected away diffusely (radiosity)
  simulation::Field<double> mirrored;     // direct beam reflected on by mirror rays (glass)
  simulation::Field<double> transmitted;  // through glazing into the building

 private:
  const viewfactor::ViewFactorModel& view_factors_;
  ShortwaveSettings settings_;
  const ElementSurfaces& surfaces_;
  std::optional<ShortwaveSolver> solver_;
  std::optional<TregenzaSkyQuadrature> sky_quadrature_;
  ShortwaveSky sky_;
  int max_iterations_ = 0;
  int unconverged_steps_ = 0;
};

// The sky of one step: the sun and the Tregenza patch radiances (zero at night).
ShortwaveSky shortwave_sky(const sky::ForcingStep& forcing, DiffuseSky model,
                           const TregenzaSkyQuadrature& sky_quadrature, double ground_albedo);

}  // namespace urbanray::radiation
