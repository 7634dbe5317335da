// One progressive pass of a frame: one sample per pixel of the view's mode (the visual picture
// under the step's sun, or the mode's field in false colour) added to the film; and the colour
// bar a field mode's picture carries.
#pragma once

#include <cstdint>
#include <optional>

#include "render/colour_bar.h"
#include "render/image_film.h"
#include "render/renderer.h"
#include "viewer/progressive_film.h"
#include "viewer/view_source.h"

namespace urbanray::viewer {

// Adds one sample per pixel of request.camera (of the film's size) with this seed: visual
// mode through Renderer::accumulate_visual with the source's sun direction at the step, a
// field mode through Renderer::accumulate_field with the source's values, elements and range.
void add_pass(const render::Renderer& renderer, const ViewSource& source,
              const FrameRequest& request, std::uint64_t seed, render::ImageFilm& film);

// The colour bar of a field mode's picture (its label, unit, range, colour map), nothing for
// the visual mode.
std::optional<render::ColourBar> colour_bar_of(const ViewSource& source, const ViewState& view);

}  // namespace urbanray::viewer
