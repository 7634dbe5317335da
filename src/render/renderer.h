// The ray-traced renderer (the thesis' Visual Renderer, section 3.1): camera rays into the
// same mesh, face layouts and element fields the physics uses, giving visual images
// (textures, sun with sharp shadows, sky light, sky background) and false-colour images of a
// per-element field with a colour bar. docs/rendering.md describes both models.
#pragma once

#include <span>

#include "materials/image.h"
#include "mesh/element.h"
#include "mesh/mesh.h"
#include "render/camera.h"
#include "render/field_settings.h"
#include "render/image_film.h"
#include "render/surface_appearance.h"
#include "render/visual_settings.h"
#include "rt/ray_tracer.h"

namespace urbanray::render {

// A false-colour image and the value range its colours (and colour bar) stand for.
struct FieldImage {
  materials::Image image;
  ValueRange range;
};

class Renderer {
 public:
  // The mesh and the ray tracer (built over that mesh) must outlive the renderer, and so must
  // the surface textures of the ground and roofs (render/surface_appearance.h).
  Renderer(const mesh::Mesh& mesh, const rt::RayTracer& tracer,
           const materials::SurfaceTextures& textures = materials::SurfaceTextures::standard());

  // Each sample's colour: at a front hit, the reflectance at the hit (SurfaceAppearance) times
  // sun_irradiance_scale max(0, n.s) (0 where a shadow ray toward the sun is blocked, or at
  // night) plus sky_ambient (1 + n_z) / 2; at a back hit, the reflectance times
  // kBackFaceAmbient sky_ambient; on a miss, sky_background. All times exposure.
  // Throws std::invalid_argument for an invalid camera or samples_per_pixel < 1.
  materials::Image render_visual(const Camera& camera, const VisualSettings& settings) const;
  // As render_visual, adding its samples to `film` (of the camera's size) instead: a
  // progressive renderer calls it once per frame with a new seed and shows the film's mean.
  void accumulate_visual(const Camera& camera, const VisualSettings& settings,
                         ImageFilm& film) const;

  // The field element_values (one per element of `elements`, a table over this renderer's
  // mesh) in false colour: a front hit takes the colour-map colour of the value of
  // elements.element_at(hit patch, hit face uv), at t = (value - min) / (max - min) clamped
  // to [0, 1] (0.5 when min == max), scaled by the view shading; misses, back faces and NaN
  // values take kFieldBackground, kFieldBackFace, kFieldNoData. Then the colour bar.
  // Throws std::invalid_argument for an invalid camera, samples_per_pixel < 1, a value count
  // other than the element count, or a given range with !(min < max).
  materials::Image render_field(const Camera& camera, std::span<const double> element_values,
                                const mesh::ElementTable& elements,
                                const FieldSettings& settings) const;
  // As render_field, with the range used (the given one, or the automatic one).
  FieldImage render_field_image(const Camera& camera, std::span<const double> element_values,
                                const mesh::ElementTable& elements,
                                const FieldSettings& settings) const;
  // The false-colour samples (as render_field) added to `film` (of the camera's size), in
  // the given range (settings.range is required: a progressive render keeps one range over
  // its frames); no colour bar (draw_colour_bar on the final image).
  void accumulate_field(const Camera& camera, std::span<const double> element_values,
                        const mesh::ElementTable& elements, const FieldSettings& settings,
                        ImageFilm& film) const;

 private:
  const mesh::Mesh& mesh_;
  const rt::RayTracer& tracer_;
  SurfaceAppearance appearance_;
};

// Back faces (seen from inside a building or under a surface) get this share of the ambient
// light and no sun: dark, but with their texture still readable.
inline constexpr float kBackFaceAmbient = 0.15f;

}  // namespace urbanray::render
