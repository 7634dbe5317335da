#include "viewer/render_inputs_view_source.h"

#include <algorithm>

#include "core/check.h"
#include "render/visual_settings.h"

namespace urbanray::viewer {
namespace {

// The steps of a source without any: one, labelled so.
constexpr const char* kNoTimeLabel = "no <time>: sun at the zenith";

}  // namespace

RenderInputsViewSource::RenderInputsViewSource(const render::RenderInputs& inputs)
    : inputs_(inputs) {}

int RenderInputsViewSource::step_count() const {
  return std::max(1, static_cast<int>(inputs_.steps().size()));
}

std::string RenderInputsViewSource::step_label(int step) const {
  if (inputs_.steps().empty()) return kNoTimeLabel;
  return inputs_.steps().at(static_cast<std::size_t>(step)).time_iso;
}

Vec3 RenderInputsViewSource::sun_direction(int step) const {
  if (inputs_.steps().empty()) return render::VisualSettings{}.sun_direction;
  return inputs_.steps().at(static_cast<std::size_t>(step)).sun_direction;
}

bool RenderInputsViewSource::has_field(render::RenderMode mode) const {
  return inputs_.has_field(mode);
}

render::ValueRange RenderInputsViewSource::range_of(render::RenderMode mode) const {
  if (mode.field().fraction) return {0.0, 1.0};
  for (const auto& [known, range] : ranges_) {
    if (known == mode) return range;
  }
  // The elements' range, with detail on or off: per-patch means lie between their elements'
  // values, so one range covers both and a colour keeps its value when D toggles detail.
  const render::ValueRange range = inputs_.field_range(mode, /*material_detail=*/true);
  ranges_.emplace_back(mode, range);
  return range;
}

FieldView RenderInputsViewSource::field(render::RenderMode mode, int step,
                                        bool material_detail) const {
  UR_CHECK(inputs_.has_field(mode), "the viewer asks only for fields the inputs have");
  // A field fixed for the run does not change with the step (and a geometry has no steps).
  const std::size_t index = render::is_step_field_mode(mode) ? static_cast<std::size_t>(step) : 0;
  if (!cached_ || cached_->mode != mode || cached_->step != index ||
      cached_->material_detail != material_detail) {
    cached_.reset();
    cached_ =
        CachedField{mode, index, material_detail, inputs_.field(mode, index, material_detail)};
  }
  const render::FieldValues& values = cached_->values;
  return FieldView{.element_values = values.values,
                   .elements = values.elements,
                   .label = values.label,
                   .unit = values.unit,
                   .range = range_of(mode),
                   .colour_map = values.colour_map};
}

}  // namespace urbanray::viewer
