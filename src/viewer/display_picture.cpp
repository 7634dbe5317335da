#include "viewer/display_picture.h"

#include <algorithm>
#include <cstdio>

#include "render/bitmap_font.h"

namespace urbanray::viewer {
namespace {

constexpr materials::Rgb8 kStripColour{16, 16, 20};
constexpr materials::Rgb8 kStatusTextColour{240, 240, 240};
constexpr int kStatusMargin = 2;  // font pixels around the text

}  // namespace

materials::Image display_picture(const render::ImageFilm& film, int width, int height,
                                 const std::optional<render::ColourBar>& colour_bar) {
  const materials::Image mean = film.to_srgb8();
  materials::Image picture;
  if (mean.width() == width && mean.height() == height) {
    picture = mean;
  } else {
    // Nearest film pixel of each display pixel's centre: a half-resolution film shows as
    // 2 x 2 blocks, without blurring the colours the values stand for.
    picture = materials::Image(width, height);
    for (int y = 0; y < height; ++y) {
      const int fy =
          std::min(static_cast<int>((y + 0.5) * mean.height() / height), mean.height() - 1);
      for (int x = 0; x < width; ++x) {
        const int fx =
            std::min(static_cast<int>((x + 0.5) * mean.width() / width), mean.width() - 1);
        picture.set(x, y, mean.at(fx, fy));
      }
    }
  }
  if (colour_bar) render::draw_colour_bar(picture, *colour_bar);
  return picture;
}

std::string status_text(const StatusLine& status) {
  char fps[32];
  if (status.frames_per_second > 0.0) {
    std::snprintf(fps, sizeof fps, "%.1f fps", status.frames_per_second);
  } else {
    std::snprintf(fps, sizeof fps, "- fps");
  }
  std::string text =
      std::string(fps) + "  " + std::string(to_string(status.mode)) + "  " + status.step_label +
      " (" + std::to_string(status.step + 1) + "/" + std::to_string(status.step_count) + ")  " +
      std::to_string(status.samples_per_pixel) + "/" + std::to_string(status.sample_cap) + " spp";
  text += status.material_detail ? "  detail on" : "  detail off";
  // A refusal comes first: it is what the user needs to read, and a narrow window cuts the
  // line's end.
  if (!status.notice.empty()) text = status.notice + "  " + text;
  return text;
}

void draw_status_line(materials::Image& image, std::string_view text,
                      const std::optional<render::ColourBar>& colour_bar) {
  if (image.empty()) return;
  const int s = std::max(1, image.height() / 360);
  const int right_edge =
      colour_bar ? render::colour_bar_layout(*colour_bar, image.width(), image.height()).panel_x
                 : image.width();
  // As many whole characters as fit left of right_edge.
  const int room = right_edge - 2 * kStatusMargin * s;
  const std::size_t fit =
      room <= 0 ? 0 : static_cast<std::size_t>((room + s) / (render::kGlyphAdvance * s));
  const std::string_view shown = text.substr(0, std::min(text.size(), fit));
  if (shown.empty()) return;
  const int strip_width =
      std::min(render::text_width(shown, s) + 2 * kStatusMargin * s, right_edge);
  const int strip_height = render::text_height(s) + 2 * kStatusMargin * s;
  const int top = std::max(image.height() - strip_height, 0);
  for (int y = top; y < image.height(); ++y) {
    for (int x = 0; x < strip_width; ++x) image.set(x, y, kStripColour);
  }
  render::draw_text(image, kStatusMargin * s, top + kStatusMargin * s, shown, s, kStatusTextColour);
}

}  // namespace urbanray::viewer
