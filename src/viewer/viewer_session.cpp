#include "viewer/viewer_session.h"

#include <algorithm>

#include "core/check.h"
#include "viewer/display_picture.h"
#include "viewer/frame_pass.h"

namespace urbanray::viewer {
namespace {

// Weight of the newest frame in the frame-rate average: steady numbers within ~10 frames.
constexpr double kFrameRateSmoothing = 0.2;

ViewChoices choices_of(const ViewSource& source) {
  ViewChoices choices;
  choices.modes.clear();
  for (const render::RenderMode mode : render::render_modes()) {
    if (!is_field_mode(mode) || source.has_field(mode)) choices.modes.push_back(mode);
  }
  choices.step_count = source.step_count();
  choices.material_detail = source.has_material_detail();
  return choices;
}

}  // namespace

ViewerSession::ViewerSession(const render::Renderer& renderer, const ViewSource& source,
                             const render::Camera& initial_camera, ViewState initial_view,
                             int sample_cap)
    : renderer_(renderer),
      source_(source),
      initial_camera_(initial_camera),
      orbit_(initial_camera),
      view_(initial_view),
      choices_(choices_of(source)),
      film_(sample_cap) {
  UR_CHECK_GE(source.step_count(), 1, "a view source has at least one step");
  UR_CHECK_NE(std::find(choices_.modes.begin(), choices_.modes.end(), view_.mode),
              choices_.modes.end(), "the viewer starts in a mode its source has");
  view_.step = std::clamp(view_.step, 0, source.step_count() - 1);
}

ActionOutcome ViewerSession::on_action(ViewAction action, double now_s) {
  if (action == ViewAction::reset_view) {
    orbit_ = OrbitCamera(initial_camera_);
    camera_changed(now_s);
    notice_.clear();
    return {true, {}};
  }
  ActionOutcome outcome = apply(view_, action, choices_);
  notice_ = outcome.notice;
  return outcome;
}

void ViewerSession::on_mouse_button(MouseButton button, bool pressed, double x_px, double y_px) {
  dragging_[static_cast<int>(button)] = pressed;
  cursor_x_px_ = x_px;
  cursor_y_px_ = y_px;
  have_cursor_ = true;
}

void ViewerSession::on_cursor_moved(double x_px, double y_px, int display_height_px, double now_s) {
  const double dx = have_cursor_ ? x_px - cursor_x_px_ : 0.0;
  const double dy = have_cursor_ ? y_px - cursor_y_px_ : 0.0;
  cursor_x_px_ = x_px;
  cursor_y_px_ = y_px;
  have_cursor_ = true;
  if (dx == 0.0 && dy == 0.0) return;
  if (dragging_[static_cast<int>(MouseButton::left)]) {
    orbit_.orbit_by_drag(dx, dy);
    camera_changed(now_s);
  } else if (dragging_[static_cast<int>(MouseButton::right)] ||
             dragging_[static_cast<int>(MouseButton::middle)]) {
    orbit_.pan_by_drag(dx, dy, display_height_px);
    camera_changed(now_s);
  }
}

void ViewerSession::on_scroll(double steps, double now_s) {
  if (steps == 0.0) return;
  orbit_.zoom_by_scroll(steps);
  camera_changed(now_s);
}

FramePictures ViewerSession::render_frame(int display_width, int display_height, double now_s) {
  const int width = std::max(display_width, 1);
  const int height = std::max(display_height, 1);
  const RenderSize size = render_size(width, height, motion_.moving(now_s));
  const FrameRequest request{orbit_.camera(size.width, size.height), view_};

  FramePictures pictures;
  if (const auto seed = film_.begin_frame(request)) {
    add_pass(renderer_, source_, request, *seed, film_.film());
    film_.pass_added();
    pictures.pass_added = true;
    if (have_last_pass_ && now_s > last_pass_time_s_) {
      const double rate = 1.0 / (now_s - last_pass_time_s_);
      frames_per_second_ =
          frames_per_second_ == 0.0
              ? rate
              : (1.0 - kFrameRateSmoothing) * frames_per_second_ + kFrameRateSmoothing * rate;
    }
    last_pass_time_s_ = now_s;
    have_last_pass_ = true;
  } else {
    have_last_pass_ = false;  // idle: the next pass's interval is not a frame time
  }

  const std::optional<render::ColourBar> bar = colour_bar_of(source_, view_);
  pictures.picture = display_picture(film_.film(), width, height, bar);
  pictures.displayed = pictures.picture;
  const StatusLine status{.frames_per_second = frames_per_second_,
                          .mode = view_.mode,
                          .step_label = source_.step_label(view_.step),
                          .step = view_.step,
                          .step_count = source_.step_count(),
                          .samples_per_pixel = film_.samples_per_pixel(),
                          .sample_cap = film_.sample_cap(),
                          .material_detail = view_.material_detail,
                          .notice = notice_};
  draw_status_line(pictures.displayed, status_text(status), bar);
  return pictures;
}

}  // namespace urbanray::viewer
