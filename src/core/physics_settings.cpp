#include "core/physics_settings.h"

namespace urbanray {

std::string_view to_string(DiffuseSky sky) {
  return sky == DiffuseSky::isotropic ? "isotropic" : "perez";
}

std::string_view to_string(BelowHorizonMiss miss) {
  return miss == BelowHorizonMiss::sky ? "sky" : "ground";
}

std::optional<DiffuseSky> diffuse_sky_from_string(std::string_view name) {
  for (const DiffuseSky sky : {DiffuseSky::perez, DiffuseSky::isotropic}) {
    if (to_string(sky) == name) return sky;
  }
  return std::nullopt;
}

std::optional<BelowHorizonMiss> below_horizon_miss_from_string(std::string_view name) {
  for (const BelowHorizonMiss miss :
       {BelowHorizonMiss::ground_beyond_domain, BelowHorizonMiss::sky}) {
    if (to_string(miss) == name) return miss;
  }
  return std::nullopt;
}

}  // namespace urbanray
