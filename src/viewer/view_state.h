// What the viewer shows apart from the camera: the mode, the time step and whether fields are
// shown per element (material detail) or per patch; and the actions the keys stand for.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/render_mode.h"

namespace urbanray::viewer {

struct ViewState {
  render::RenderMode mode;      // visual unless set
  int step = 0;                 // index into the source's steps
  bool material_detail = true;  // fields per element (windows apart) or per-patch means
  constexpr bool operator==(const ViewState&) const = default;
};

// What a key asks for (key_bindings.h maps GLFW key codes to these).
enum class ViewAction : std::uint8_t {
  next_mode,  // cycle through the modes the source has
  // Select mode n of render::render_modes() directly (1: visual, 2: temperature, ...; keys 1-9
  // and 0 for the tenth).
  show_mode_1,
  show_mode_2,
  show_mode_3,
  show_mode_4,
  show_mode_5,
  show_mode_6,
  show_mode_7,
  show_mode_8,
  show_mode_9,
  show_mode_10,
  previous_step,
  next_step,
  toggle_detail,
  screenshot,  // these three are the window's business, not the view state's
  reset_view,
  quit,
};

// What applying an action did to the state.
struct ActionOutcome {
  bool changed = false;  // the state is different (the film must restart)
  std::string notice;    // for the status line, e.g. why a mode cannot be shown
};

// What the state can be set to, as the view source has it.
struct ViewChoices {
  std::vector<render::RenderMode> modes{
      render::RenderMode::visual()};  // in cycling order, visual first
  int step_count = 1;                 // >= 1
  bool material_detail = true;        // whether per-element fields differ from per-patch ones
};

// The mode a show_mode_n action selects (render::render_modes()[n - 1]); nothing when there
// are fewer modes, or for another action.
std::optional<render::RenderMode> mode_of_action(ViewAction action);

// Applies an action to the state: modes cycle through choices.modes (in their order), a mode
// not among them (or a mode number past the last) is refused with a notice, steps wrap around [0,
// step_count), detail toggles (refused with a notice in a field mode when the source has none).
// Screenshot, reset and quit leave the state as it is.
ActionOutcome apply(ViewState& state, ViewAction action, const ViewChoices& choices);

}  // namespace urbanray::viewer
