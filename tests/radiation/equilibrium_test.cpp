// Kirchhoff's law on sampled geometry: in an isothermal world - every surface, the sky and the
// ground beyond the domain at one temperature T - every surface and every sensor receives
// exactly sigma T^4, whatever the emissivities, because each element's rays land in sky,
// elements or beyond the domain with shares that sum to one (closure).
#include <gtest/gtest.h>

#include "core/physical_constants.h"
#include "radiation/element_surfaces.h"
#include "radiation/longwave.h"
#include "viewfactor/point_view.h"
#include "viewfactor/view_factor_scenes.h"
#include "viewfactor/view_factors.h"

namespace urbanray::radiation {
namespace {

TEST(LongwaveEquilibrium, IsothermalCanyonReceivesBlackBodyEverywhere) {
  using namespace viewfactor::testing;
  const auto prepared = prepare(street_canyon(10.0, 12.0, 30.0, 2.0));
  viewfactor::ViewFactorSettings settings;
  settings.sample_grid_n = 2;
  settings.rays_per_point = 32;
  const auto vf = viewfactor::compute_view_factors(*prepared.mesh, prepared.elements,
                                                   *prepared.tracer, settings, 7);
  ElementSurfaces surfaces = element_surfaces(*prepared.mesh, prepared.elements);
  // Mixed emissivities, so that reflection matters.
  for (std::size_t e = 0; e < surfaces.size(); ++e) surfaces.emissivity[e] = e % 2 ? 0.3 : 0.95;

  const double t_K = 290.0;
  const double black_W_m2 = black_body_exitance_W_m2(t_K);
  LongwaveSolver solver(surfaces, vf.sky, vf.factors, {1e-9, 10000});
  const std::vector<double> temperature(surfaces.size(), t_K);
  std::vector<double> incoming(surfaces.size(), 0.0), outgoing(surfaces.size(), 0.0);
  const ExchangeResult result =
      solver.solve({black_W_m2, black_W_m2}, temperature, incoming, outgoing);
  ASSERT_TRUE(result.converged);
  for (std::size_t e = 0; e < surfaces.size(); ++e) {
    ASSERT_NEAR(incoming[e], black_W_m2, 1e-6 * black_W_m2) << e;
    ASSERT_NEAR(outgoing[e], black_W_m2, 1e-6 * black_W_m2) << e;
  }

  // A sensor plane in the canyon sees the same.
  const std::vector<viewfactor::OrientedPoint> planes{{{15.0, 5.0, 1.5}, {0, 0, 1}},
                                                      {{15.0, 5.0, 1.5}, {0, 1, 0}}};
  const auto views = viewfactor::compute_point_views(
      prepared.elements, *prepared.tracer, planes, 512, BelowHorizonMiss::ground_beyond_domain, 3);
  for (const auto& view : views) {
    double received = (view.sky_view_factor + view.beyond_domain_fraction) * black_W_m2;
    for (std::size_t k = 0; k < view.to_element.size(); ++k) {
      received += view.factor[k] * outgoing[view.to_element[k]];
    }
    EXPECT_NEAR(received, black_W_m2, 1e-6 * black_W_m2);
  }
}

}  // namespace
}  // namespace urbanray::radiation
