#include "radiation/exchange_geometry.h"

#include "core/check.h"

namespace urbanray::radiation {

ExchangeGeometry::ExchangeGeometry(const ElementSurfaces& surfaces_,
                                   const viewfactor::SkyView& sky_view_,
                                   const viewfactor::ElementFactors& factors_)
    : surfaces(surfaces_), sky_view(sky_view_), factors(factors_) {
  UR_CHECK(sky_view.sky_view_factor.size() == surfaces.size() &&
               sky_view.beyond_domain_fraction.size() == surfaces.size() &&
               factors.element_count() == surfaces.size(),
           "view factors and surfaces of the same elements");
}

}  // namespace urbanray::radiation
