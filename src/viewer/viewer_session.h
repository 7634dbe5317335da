// The interactive viewer without its window: the orbit camera, the view state, the progressive
// film and the interactive resolution, driven by input events and asked for one frame at a
// time. viewer_window.h feeds it GLFW's events and shows its frames; tests drive it directly.
#pragma once

#include <cstdint>
#include <string>

#include "materials/image.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "viewer/interactive_resolution.h"
#include "viewer/orbit_camera.h"
#include "viewer/progressive_film.h"
#include "viewer/view_source.h"
#include "viewer/view_state.h"

namespace urbanray::viewer {

enum class MouseButton : std::uint8_t { left, right, middle };

// What a frame made.
struct FramePictures {
  materials::Image picture;    // the render with its colour bar: what a screenshot saves
  materials::Image displayed;  // the picture with the status line: what the window shows
  bool pass_added = false;     // false once the film holds its cap of samples
};

class ViewerSession {
 public:
  // renderer and source must outlive the session. initial_camera (valid) is where the view
  // starts and where reset_view returns; initial_view.mode must be visual or a mode the
  // source has.
  ViewerSession(const render::Renderer& renderer, const ViewSource& source,
                const render::Camera& initial_camera, ViewState initial_view = {},
                int sample_cap = kDefaultSampleCap);

  // A key's action at time now_s: view-state actions as viewer::apply does them,
  // reset_view back to the initial camera; screenshot and quit are the caller's (no effect).
  ActionOutcome on_action(ViewAction action, double now_s);
  // A mouse button pressed or released with the cursor at (x, y) (pixels, y down).
  void on_mouse_button(MouseButton button, bool pressed, double x_px, double y_px);
  // The cursor moved to (x, y): with the left button held the view orbits, with the right
  // or middle one it pans, for a display display_height_px high.
  void on_cursor_moved(double x_px, double y_px, int display_height_px, double now_s);
  // Scroll by steps wheel notches (positive: zoom in).
  void on_scroll(double steps, double now_s);

  // One frame for a display of width x height pixels at time now_s: the request (the orbit's
  // camera at the interactive resolution, the view state), at most one pass added to the
  // film, the pictures at display size.
  FramePictures render_frame(int display_width, int display_height, double now_s);

  const OrbitCamera& orbit() const { return orbit_; }
  const ViewState& view() const { return view_; }
  const ProgressiveFilm& film() const { return film_; }
  // What the view can be set to: the modes the source can show (visual first), its steps, and
  // whether it has material detail.
  const ViewChoices& choices() const { return choices_; }
  // Whether the camera is moving (so frames are at the reduced resolution) at now_s.
  bool camera_moving(double now_s) const { return motion_.moving(now_s); }

 private:
  void camera_changed(double now_s) { motion_.camera_changed(now_s); }

  const render::Renderer& renderer_;
  const ViewSource& source_;
  render::Camera initial_camera_;
  OrbitCamera orbit_;
  ViewState view_;
  ViewChoices choices_;
  ProgressiveFilm film_;
  MotionTracker motion_;
  bool dragging_[3] = {false, false, false};  // by MouseButton
  bool have_cursor_ = false;
  double cursor_x_px_ = 0.0, cursor_y_px_ = 0.0;
  std::string notice_;
  // Frame rate: an exponential moving average of the rate of frames that added a pass.
  double last_pass_time_s_ = 0.0;
  bool have_last_pass_ = false;
  double frames_per_second_ = 0.0;
};

}  // namespace urbanray::viewer
