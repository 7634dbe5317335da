#include "viewer/frame_pass.h"

#include "core/check.h"

namespace urbanray::viewer {

void add_pass(const render::Renderer& renderer, const ViewSource& source,
              const FrameRequest& request, std::uint64_t seed, render::ImageFilm& film) {
  const ViewState& view = request.view;
  if (!is_field_mode(view.mode)) {
    render::VisualSettings visual;
    visual.sun_direction = source.sun_direction(view.step);
    visual.material_detail = view.material_detail;
    visual.samples_per_pixel = 1;
    visual.seed = seed;
    renderer.accumulate_visual(request.camera, visual, film);
    return;
  }
  const FieldView field = source.field(view.mode, view.step, view.material_detail);
  UR_CHECK_NE(field.elements, nullptr, "a field view names its element table");
  render::FieldSettings settings;
  settings.colour_map = field.colour_map;
  settings.range = field.range;
  settings.label = field.label;
  settings.unit = field.unit;
  settings.samples_per_pixel = 1;
  settings.seed = seed;
  renderer.accumulate_field(request.camera, field.element_values, *field.elements, settings, film);
}

std::optional<render::ColourBar> colour_bar_of(const ViewSource& source, const ViewState& view) {
  if (!is_field_mode(view.mode)) return std::nullopt;
  const FieldView field = source.field(view.mode, view.step, view.material_detail);
  return render::ColourBar{.colour_map = field.colour_map,
                           .range = field.range,
                           .label = field.label,
                           .unit = field.unit};
}

}  // namespace urbanray::viewer
