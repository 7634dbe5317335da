// What the shortwave and longwave exchange share: the elements' surfaces and the view factors
// from them to the sky, to each other and beyond the domain, checked to describe the same
// elements. The references must outlive it.
#pragma once

#include "radiation/element_surfaces.h"
#include "viewfactor/element_factors.h"
#include "viewfactor/sky_view.h"

namespace urbanray::radiation {

struct ExchangeGeometry {
  ExchangeGeometry(const ElementSurfaces& surfaces, const viewfactor::SkyView& sky_view,
                   const viewfactor::ElementFactors& factors);

  std::size_t size() const { return surfaces.size(); }

  const ElementSurfaces& surfaces;
  const viewfactor::SkyView& sky_view;
  const viewfactor::ElementFactors& factors;
};

}  // namespace urbanray::radiation
