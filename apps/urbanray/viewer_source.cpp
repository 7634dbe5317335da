#include "apps/urbanray/viewer_source.h"

#include <algorithm>

#include "core/check.h"
#include "render/visual_settings.h"

namespace urbanray::cli {
namespace {

// The steps of a source without any: one, labelled so.
constexpr const char* kNoTimeLabel = "no <time>: sun at the zenith";

}  // namespace

RenderInputsViewSource::RenderInputsViewSource(const RenderInputs& inputs) : inputs_(inputs) {}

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
  return render::is_field_mode(mode) && inputs_.has_field(mode);
}

render::ValueRange RenderInputsViewSource::range_of(render::RenderMode mode) const {
  if (mode == render::RenderMode::sky_view || mode == render::RenderMode::sunlit) return {0.0, 1.0};
  if (const auto known = ranges_.find(mode); known != ranges_.end()) return known->second;
  // The elements' range, with detail on or off: per-patch means lie between their elements'
  // values, so one range covers both and a colour keeps its value when D toggles detail.
  const render::ValueRange range = inputs_.field_range(mode, /*material_detail=*/true);
  ranges_.emplace(mode, range);
  return range;
}

viewer::FieldView RenderInputsViewSource::field(render::RenderMode mode, int step,
                                                bool material_detail) const {
  UR_CHECK(inputs_.has_field(mode), "the viewer asks only for fields the inputs have");
  // sky_view does not change with the step (and a geometry has no steps).
  const std::size_t index =
      mode == render::RenderMode::sky_view ? 0 : static_cast<std::size_t>(step);
  if (!cached_ || cached_->mode != mode || cached_->step != index ||
      cached_->material_detail != material_detail) {
    cached_.reset();
    cached_ =
        CachedField{mode, index, material_detail, inputs_.field(mode, index, material_detail)};
  }
  const FieldValues& values = cached_->values;
  return viewer::FieldView{.element_values = values.values,
                           .elements = values.elements,
                           .label = values.label,
                           .unit = values.unit,
                           .range = range_of(mode),
                           .colour_map = mode == render::RenderMode::temperature
                                             ? render::ColourMap::inferno
                                             : render::ColourMap::viridis};
}

}  // namespace urbanray::cli
