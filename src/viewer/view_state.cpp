#include "viewer/view_state.h"

#include <algorithm>
#include <span>

#include "core/check.h"

namespace urbanray::viewer {
namespace {

ActionOutcome select_mode(ViewState& state, render::RenderMode mode,
                          std::span<const render::RenderMode> available) {
  if (std::find(available.begin(), available.end(), mode) == available.end()) {
    return {false, "no " + std::string(to_string(mode)) + " field to show (view a run: --run DIR)"};
  }
  if (state.mode == mode) return {};
  state.mode = mode;
  return {true, {}};
}

ActionOutcome next_mode(ViewState& state, std::span<const render::RenderMode> available) {
  UR_CHECK(!available.empty(), "the viewer has at least the visual mode");
  const auto current = std::find(available.begin(), available.end(), state.mode);
  const auto next = (current == available.end() || current + 1 == available.end())
                        ? available.begin()
                        : current + 1;
  if (*next == state.mode) return {};
  state.mode = *next;
  return {true, {}};
}

ActionOutcome step_by(ViewState& state, int delta, int step_count) {
  UR_CHECK_GE(step_count, 1, "the viewer has at least one step");
  const int step = ((state.step + delta) % step_count + step_count) % step_count;
  if (step == state.step) return {};
  state.step = step;
  return {true, {}};
}

}  // namespace

std::optional<render::RenderMode> mode_of_action(ViewAction action) {
  const int first = static_cast<int>(ViewAction::show_mode_1);
  const int number = static_cast<int>(action) - first + 1;
  if (number < 1 || number > 10) return std::nullopt;
  const std::span<const render::RenderMode> modes = render::render_modes();
  if (static_cast<std::size_t>(number) > modes.size()) return std::nullopt;
  return modes[static_cast<std::size_t>(number - 1)];
}

ActionOutcome apply(ViewState& state, ViewAction action, const ViewChoices& choices) {
  const std::span<const render::RenderMode> available_modes = choices.modes;
  const int step_count = choices.step_count;
  switch (action) {
    case ViewAction::next_mode: return next_mode(state, available_modes);
    case ViewAction::show_mode_1:
    case ViewAction::show_mode_2:
    case ViewAction::show_mode_3:
    case ViewAction::show_mode_4:
    case ViewAction::show_mode_5:
    case ViewAction::show_mode_6:
    case ViewAction::show_mode_7:
    case ViewAction::show_mode_8:
    case ViewAction::show_mode_9:
    case ViewAction::show_mode_10: {
      const std::optional<render::RenderMode> mode = mode_of_action(action);
      if (!mode) return {false, "no mode of that number (M cycles through the modes)"};
      return select_mode(state, *mode, available_modes);
    }
    case ViewAction::previous_step: return step_by(state, -1, step_count);
    case ViewAction::next_step: return step_by(state, +1, step_count);
    case ViewAction::toggle_detail:
      // In the visual mode detail draws the windows, or without it the plain walls the
      // physics sees then; a field mode needs a source with per-element values.
      if (is_field_mode(state.mode) && !choices.material_detail) {
        return {false, "no material detail to toggle (urbanray run --material-detail)"};
      }
      state.material_detail = !state.material_detail;
      return {true, {}};
    case ViewAction::screenshot:
    case ViewAction::reset_view:
    case ViewAction::quit: return {};
  }
  return {};
}

}  // namespace urbanray::viewer
