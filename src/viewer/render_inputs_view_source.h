// The viewer's data source (viewer/view_source.h) over render::RenderInputs: a
// finished run's steps and fields (`urbanray view --run DIR`), or a scene's geometry alone
// (the visual mode and the sky view factor).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/render_inputs.h"
#include "render/render_mode.h"
#include "viewer/view_source.h"

namespace urbanray::viewer {

class RenderInputsViewSource final : public ViewSource {
 public:
  // inputs must outlive the source.
  explicit RenderInputsViewSource(const render::RenderInputs& inputs);

  // The inputs' steps; a geometry without <time> has none, and is shown as one step with the
  // sun at the zenith (render::VisualSettings' default).
  int step_count() const override;
  std::string step_label(int step) const override;
  Vec3 sun_direction(int step) const override;

  bool has_field(render::RenderMode mode) const override;
  bool has_material_detail() const override { return inputs_.material_detail(); }
  // In the field's own colour map (its descriptor's: inferno for temperature). The range:
  // [0, 1] for the fractions (sky view, sunlit), else RenderInputs::field_range of the elements
  // (the finite values' min and max over all steps), so a colour means the same value at
  // every step and with detail on or off.
  FieldView field(render::RenderMode mode, int step, bool material_detail) const override;

  // The colour range of a field mode over all steps (as field() gives it).
  render::ValueRange range_of(render::RenderMode mode) const;

 private:
  const render::RenderInputs& inputs_;
  // The last field asked for (the viewer asks for the same one every frame; the per-patch
  // means are computed once).
  struct CachedField {
    render::RenderMode mode;
    std::size_t step;
    bool material_detail;
    render::FieldValues values;
  };
  mutable std::optional<CachedField> cached_;
  mutable std::vector<std::pair<render::RenderMode, render::ValueRange>> ranges_;
};

}  // namespace urbanray::viewer
