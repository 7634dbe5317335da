#include "core/physics_settings.h"

namespace urbanray {

std::string_view to_string(DiffuseSky sky) {
  return sky == DiffuseSky::isotropic ? "isotropic" : "perez";
}

std::string_view to_string(BelowHorizonMiss miss) {
  return miss == BelowHorizonMiss::sky ? "sky" : "ground";
}

std::optional<DiffuseSky> diffuse_sky_from_string(std::string_view name) {
  for (const DiffuseSky sky : kDiffuseSkies) {
    if (to_string(sky) == name) return sky;
  }
  return std::nullopt;
}

std::optional<BelowHorizonMiss> below_horizon_miss_from_string(std::string_view name) {
  for (const BelowHorizonMiss miss : kBelowHorizonMisses) {
    if (to_string(miss) == name) return miss;
  }
  return std::nullopt;
}

std::vector<std::string> diffuse_sky_names() {
  std::vector<std::string> names;
  for (const DiffuseSky sky : kDiffuseSkies) names.emplace_back(to_string(sky));
  return names;
}

std::vector<std::string> below_horizon_miss_names() {
  std::vector<std::string> names;
  for (const BelowHorizonMiss miss : kBelowHorizonMisses) names.emplace_back(to_string(miss));
  return names;
}

}  // namespace urbanray
