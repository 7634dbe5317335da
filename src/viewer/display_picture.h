// What the window shows of a frame: the film's mean in sRGB scaled to the display (a reduced
// resolution film while the camera moves), with the colour bar of a field mode, and the
// status line drawn over it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "materials/image.h"
#include "render/colour_bar.h"
#include "render/image_film.h"
#include "render/render_mode.h"

namespace urbanray::viewer {

// The film's mean (ImageFilm::to_srgb8) scaled to width x height by the nearest film pixel,
// then the colour bar drawn over its right edge when there is one.
materials::Image display_picture(const render::ImageFilm& film, int width, int height,
                                 const std::optional<render::ColourBar>& colour_bar);

// What the status line says.
struct StatusLine {
  double frames_per_second = 0.0;  // 0: not measured yet
  render::RenderMode mode;         // visual unless set
  std::string step_label;
  int step = 0, step_count = 1;
  int samples_per_pixel = 0, sample_cap = 1;
  bool material_detail = true;
  std::string notice;  // the last refused key's reason, if any
};

// "12.5 fps  temperature  2003-07-30T12:30:00+01:00 (3/24)  64/256 spp  detail on", after
// the notice when there is one.
std::string status_text(const StatusLine& status);

// Draws text in the bitmap font (scale max(1, height / 360)) on a dark strip at the bottom
// left, cut to the columns left of the colour bar's panel when there is one.
void draw_status_line(materials::Image& image, std::string_view text,
                      const std::optional<render::ColourBar>& colour_bar);

}  // namespace urbanray::viewer
