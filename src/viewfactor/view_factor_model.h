// The view-factor model, first in a simulation's pipeline: at setup it samples the geometry
// once (compute_view_factors: sample points, sky view factors and Tregenza bins, sparse
// element factors); at every step it traces one shadow ray per sample point toward the sun
// and publishes the sunlit fraction of every element.
#pragma once

#include <cstdint>
#include <optional>

#include "mesh/element.h"
#include "simulation/model.h"
#include "simulation/simulation.h"
#include "viewfactor/view_factors.h"

namespace urbanray::viewfactor {

class ViewFactorModel final : public simulation::Model {
 public:
  // `elements` must outlive the model.
  ViewFactorModel(const mesh::ElementTable& elements, ViewFactorSettings settings,
                  std::uint64_t seed);

  std::string_view name() const override { return "view_factors"; }
  void setup(simulation::Simulation& simulation) override;
  void step(simulation::Simulation& simulation, const simulation::StepContext& step) override;

  // Valid after setup.
  const ViewFactors& view_factors() const;
  const mesh::ElementTable& elements() const { return elements_; }
  const ViewFactorSettings& settings() const { return settings_; }
  std::uint64_t shadow_rays_traced() const { return shadow_rays_traced_; }

  // Share of each element's sample points that see the sun this step (0 at night).
  simulation::Field<double> sunlit_fraction;

 private:
  const mesh::ElementTable& elements_;
  ViewFactorSettings settings_;
  std::uint64_t seed_;
  std::optional<ViewFactors> view_factors_;
  std::uint64_t shadow_rays_traced_ = 0;
};

// The unit vector toward the sun of a step (x east, y north, z up).
Vec3 sun_direction_of(const sky::ForcingStep& forcing);
// Whether the sun's centre is above the horizon (topocentric zenith < 90 degrees).
bool sun_is_up(const sky::ForcingStep& forcing);

}  // namespace urbanray::viewfactor
