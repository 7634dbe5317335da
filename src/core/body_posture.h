// How the person whose mean radiant temperature a six-directional sensor gives stands: the
// angular weights of the six directions (radiation/mean_radiant_temperature.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace urbanray {

enum class Posture : std::uint8_t {
  standing,  // 0.22 for each side, 0.06 for above and below: a standing or walking person
             // (Thorsson, Lindberg, Eliasson & Holmer 2007, after Höppe 1992)
  sphere,    // 1/6 each: a spherical body, the globe thermometer's view
};

inline std::string_view to_string(Posture posture) {
  return posture == Posture::sphere ? "sphere" : "standing";
}

inline std::optional<Posture> posture_from_string(std::string_view name) {
  if (name == "standing") return Posture::standing;
  if (name == "sphere") return Posture::sphere;
  return std::nullopt;
}

}  // namespace urbanray
