#include "viewer/key_bindings.h"

#define GLFW_INCLUDE_NONE  // only the key codes: no OpenGL header
#include <GLFW/glfw3.h>

namespace urbanray::viewer {

std::optional<ViewAction> action_for_key(int glfw_key) {
  switch (glfw_key) {
    case GLFW_KEY_M: return ViewAction::next_mode;
    case GLFW_KEY_1:
    case GLFW_KEY_KP_1: return ViewAction::show_mode_1;
    case GLFW_KEY_2:
    case GLFW_KEY_KP_2: return ViewAction::show_mode_2;
    case GLFW_KEY_3:
    case GLFW_KEY_KP_3: return ViewAction::show_mode_3;
    case GLFW_KEY_4:
    case GLFW_KEY_KP_4: return ViewAction::show_mode_4;
    case GLFW_KEY_5:
    case GLFW_KEY_KP_5: return ViewAction::show_mode_5;
    case GLFW_KEY_6:
    case GLFW_KEY_KP_6: return ViewAction::show_mode_6;
    case GLFW_KEY_7:
    case GLFW_KEY_KP_7: return ViewAction::show_mode_7;
    case GLFW_KEY_8:
    case GLFW_KEY_KP_8: return ViewAction::show_mode_8;
    case GLFW_KEY_9:
    case GLFW_KEY_KP_9: return ViewAction::show_mode_9;
    case GLFW_KEY_0:
    case GLFW_KEY_KP_0: return ViewAction::show_mode_10;
    case GLFW_KEY_LEFT:
    case GLFW_KEY_COMMA: return ViewAction::previous_step;
    case GLFW_KEY_RIGHT:
    case GLFW_KEY_PERIOD: return ViewAction::next_step;
    case GLFW_KEY_D: return ViewAction::toggle_detail;
    case GLFW_KEY_S:
    case GLFW_KEY_F12: return ViewAction::screenshot;
    case GLFW_KEY_R: return ViewAction::reset_view;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: return ViewAction::quit;
    default: return std::nullopt;
  }
}

}  // namespace urbanray::viewer
