// The render modes by name, for the viewer's tests (render/render_mode.h).
#pragma once

#include <string_view>

#include "render/render_mode.h"

namespace urbanray::viewer::testing {

inline render::RenderMode mode_named(std::string_view name) {
  return *render::render_mode_from_string(name);
}

}  // namespace urbanray::viewer::testing
