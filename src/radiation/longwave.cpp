#include "radiation/longwave.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/check.h"
#include "core/physical_constants.h"

namespace urbanray::radiation {

LongwaveSolver::LongwaveSolver(const ElementSurfaces& surfaces, const viewfactor::SkyView& sky_view,
                               const viewfactor::ElementFactors& factors, ExchangeSettings settings)
    : geometry_(surfaces, sky_view, factors),
      settings_(settings),
      external_W_m2_(surfaces.size(), 0.0),
      emitted_W_m2_(surfaces.size(), 0.0),
      reflectance_(surfaces.size(), 0.0) {
  for (std::size_t i = 0; i < surfaces.size(); ++i) reflectance_[i] = 1.0 - surfaces.emissivity[i];
}

ExchangeResult LongwaveSolver::solve(const LongwaveSky& sky,
                                     std::span<const double> surface_temperature_K,
                                     std::span<double> incoming_W_m2,
                                     std::span<double> outgoing_W_m2) {
  const ElementSurfaces& surfaces = geometry_.surfaces;
  const viewfactor::SkyView& sky_view = geometry_.sky_view;
  const std::size_t n = geometry_.size();
  UR_CHECK(
      surface_temperature_K.size() == n && incoming_W_m2.size() == n && outgoing_W_m2.size() == n,
      "one value per element");
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        emitted_W_m2_[i] = surfaces.emissivity[i] *
                                           black_body_exitance_W_m2(surface_temperature_K[i]);
                        external_W_m2_[i] =
                            sky_view.sky_view_factor[i] * sky.sky_longwave_W_m2 +
                            sky_view.beyond_domain_fraction[i] * sky.beyond_domain_exitance_W_m2;
                      }
                    });
  return solve_exchange(geometry_.factors, external_W_m2_, emitted_W_m2_, reflectance_,
                        incoming_W_m2, outgoing_W_m2, settings_);
}

}  // namespace urbanray::radiation
