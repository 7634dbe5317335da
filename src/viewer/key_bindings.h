// The viewer's keys: a GLFW key code to the action it stands for (docs/viewer.md, "Controls").
// A pure function, so the bindings are tested without a window.
#pragma once

#include <optional>

#include "viewer/view_state.h"

namespace urbanray::viewer {

// The action of a key press (GLFW_KEY_* code; GLFW names keys by their US-layout position),
// or nothing for a key without one:
//   M next mode; 1-9 and 0 (and the keypad's) the modes of render::render_modes() in order
//   (1 visual, 2 temperature, 3 shortwave, 4 longwave, 5 sensible heat, 6 sky view, 7 sunlit,
//   ...); Left or comma the previous step, Right or period the next; D material detail on
//   and off; S or F12 screenshot; R reset the view; Esc or Q quit.
std::optional<ViewAction> action_for_key(int glfw_key);

}  // namespace urbanray::viewer
