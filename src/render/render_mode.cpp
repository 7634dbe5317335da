#include "render/render_mode.h"

#include "core/check.h"

namespace urbanray::render {

std::string_view to_string(RenderMode mode) {
  switch (mode) {
    case RenderMode::visual: return "visual";
    case RenderMode::temperature: return "temperature";
    case RenderMode::shortwave: return "shortwave";
    case RenderMode::longwave: return "longwave";
    case RenderMode::sky_view: return "sky_view";
    case RenderMode::sunlit: return "sunlit";
  }
  UR_CHECK(false, "a known render mode");
  return {};
}

std::optional<RenderMode> render_mode_from_string(std::string_view name) {
  for (const RenderMode mode : kRenderModes) {
    if (to_string(mode) == name) return mode;
  }
  return std::nullopt;
}

std::string render_mode_names() {
  std::string names;
  for (const RenderMode mode : kRenderModes) {
    names += (names.empty() ? "" : ", ") + std::string(to_string(mode));
  }
  return names;
}

FieldDescription field_description(RenderMode mode) {
  switch (mode) {
    case RenderMode::temperature: return {"surface temperature", "K", "surface_temperature_K"};
    case RenderMode::shortwave: return {"absorbed shortwave", "W/m2", "absorbed_shortwave_W_m2"};
    case RenderMode::longwave: return {"incoming longwave", "W/m2", "incoming_longwave_W_m2"};
    case RenderMode::sky_view: return {"sky view factor", "-", ""};
    case RenderMode::sunlit: return {"sunlit fraction", "-", "sunlit_fraction"};
    case RenderMode::visual: break;
  }
  UR_CHECK(false, "a field mode has a field");
  return {};
}

}  // namespace urbanray::render
