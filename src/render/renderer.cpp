#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/angles.h"
#include "core/check.h"
#include "render/camera_samples.h"
#include "render/colour_bar.h"
#include "render/image_film.h"

namespace urbanray::render {
namespace {

void require_samples(int samples_per_pixel) {
  if (samples_per_pixel < 1) {
    throw std::invalid_argument("samples per pixel must be at least 1, got " +
                                std::to_string(samples_per_pixel));
  }
}

// Shadow rays start this far off the surface along its normal, so that they do not hit the
// surface they leave: 1 mm near the origin, growing with the coordinates' magnitude so that
// it stays well above float rounding (about 160 float ulps at 1 km).
float shadow_ray_offset_m(const Vec3& point) {
  const double magnitude =
      std::max({std::abs(point.x), std::abs(point.y), std::abs(point.z), 100.0});
  return static_cast<float>(1e-5 * magnitude);
}

constexpr std::uint32_t kNoShadowRay = std::numeric_limits<std::uint32_t>::max();

// How many samples ahead the shading loops prefetch a hit's patch: far enough to cover a
// cache miss (a sample's work there is some tens of nanoseconds).
constexpr std::size_t kPatchPrefetchDistance = 16;

// Distant hits scatter over the mesh's many patches: a hint to load the patch of sample
// i + kPatchPrefetchDistance (its member at `field`) while sample i is shaded, so that the
// cache misses overlap the work instead of queueing.
template <typename Field>
void prefetch_patch_ahead(const mesh::Mesh& mesh, const CameraBatch& batch, std::size_t i,
                          Field mesh::Patch::*field) {
  if (i + kPatchPrefetchDistance >= batch.hits.size()) return;
  const std::uint32_t ahead = batch.hits[i + kPatchPrefetchDistance].patch_id;
  if (ahead != rt::kNoPatch) __builtin_prefetch(&(mesh.patches[ahead].*field));
}

// What a false-colour sample saw: an element (front hit), or one of these.
constexpr std::uint32_t kMissed = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kBackFace = kMissed - 1;

struct FieldSample {
  std::uint32_t element = kMissed;
  float shade = 1.0f;
};

void require_film_of(const Camera& camera, const ImageFilm& film) {
  if (film.width() != camera.width || film.height() != camera.height) {
    throw std::invalid_argument("the film is " + std::to_string(film.width()) + "x" +
                                std::to_string(film.height()) + " pixels, the camera " +
                                std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
}

void require_field_inputs(const mesh::Mesh& mesh, std::span<const double> element_values,
                          const mesh::ElementTable& elements, const FieldSettings& settings) {
  if (element_values.size() != elements.elements.size()) {
    throw std::invalid_argument("the field has " + std::to_string(element_values.size()) +
                                " values for " + std::to_string(elements.elements.size()) +
                                " elements");
  }
  if (elements.first_element_of_patch.size() != mesh.patches.size() + 1) {
    throw std::invalid_argument("the element table is not over this renderer's mesh (" +
                                std::to_string(elements.first_element_of_patch.size() - 1) +
                                " patches, the mesh has " + std::to_string(mesh.patches.size()) +
                                ")");
  }
  if (settings.range && !(settings.range->min < settings.range->max)) {
    throw std::invalid_argument("the colour range needs min < max, got " +
                                format_tick(settings.range->min) + "," +
                                format_tick(settings.range->max));
  }
}

// What one camera ray of a false-colour render saw.
FieldSample field_sample(const mesh::Mesh& mesh, const rt::Hit& hit, const rt::Ray& ray,
                         const mesh::ElementTable& elements, float view_shading) {
  FieldSample sample;
  if (!hit.hit()) {
    sample.element = kMissed;
  } else if (!hit.front) {
    sample.element = kBackFace;
  } else {
    sample.element = elements.element_at(hit.patch_id, hit.face_uv_m);
    const double c = std::abs(dot(to_double(ray.direction), mesh.patches[hit.patch_id].normal));
    sample.shade = 1.0f - view_shading + view_shading * static_cast<float>(c);
  }
  return sample;
}

// The colour of one false-colour sample in the range (span = max - min).
LinearRgb field_colour(const FieldSample& s, std::span<const double> element_values,
                       const ValueRange& range, ColourMap map) {
  if (s.element == kMissed) return kFieldBackground;
  if (s.element == kBackFace) return kFieldBackFace;
  const double v = element_values[s.element];
  if (std::isnan(v)) return kFieldNoData;
  const double span = range.max - range.min;
  const double t = span > 0.0 ? (v - range.min) / span : 0.5;
  return colour_map_linear(map, t) * s.shade;
}

// A camera ray's footprint on the surface it hits, for the texture's mip level: the ray cone
// of Akenine-Moller et al., "Texture Level of Detail Strategies for Real-Time Ray Tracing"
// (Ray Tracing Gems, 2019, ch. 20): the cone's width at distance t is t times the spread
// angle of a pixel (2 tan(fov / 2) / height radians, a sample's share of it with k^2 samples
// per pixel: divided by k), and on a surface at angle theta to the ray it stretches by
// 1 / |cos theta| (their eq. 34 without the triangle's texel density, which the texture
// gives: mip_texture.h). The stretch is capped at kMaxFootprintStretch: grazing hits read the
// texture's smallest levels either way.
constexpr float kMaxFootprintStretch = 1000.0f;

float sample_spread(const Camera& camera, int samples_per_pixel) {
  const double pixel = 2.0 * std::tan(radians(0.5 * camera.fov_deg)) / camera.height;
  return static_cast<float>(pixel / std::sqrt(static_cast<double>(samples_per_pixel)));
}

// What the visual shading of every batch shares: the scene and the settings' derived values.
struct VisualShading {
  const mesh::Mesh& geometry;
  const rt::RayTracer& tracer;
  const SurfaceAppearance& appearance;
  const VisualSettings& settings;
  bool day = false;
  Vec3 sun;     // unit, toward the sun (by day)
  Vec3f sun_f;  // the same in float, the shadow rays' direction
  float sun_scale = 0.0f, ambient = 0.0f, exposure = 0.0f;
  float spread = 0.0f;  // radians, a sample's ray cone (sample_spread)

  VisualShading(const mesh::Mesh& m, const rt::RayTracer& t, const SurfaceAppearance& a,
                const VisualSettings& s, const Camera& camera)
      : geometry(m),
        tracer(t),
        appearance(a),
        settings(s),
        day(s.sun_direction.z > 0.0),
        sun(day ? normalize(s.sun_direction) : Vec3{0.0, 0.0, 1.0}),
        sun_f(to_float(sun)),
        sun_scale(static_cast<float>(s.sun_irradiance_scale)),
        ambient(static_cast<float>(s.sky_ambient)),
        exposure(static_cast<float>(s.exposure)),
        spread(sample_spread(camera, s.samples_per_pixel)) {}

  // Shades every sample of the batch (Renderer::render_visual states the model) and hands
  // emit(i, colour) each sample's colour, in batch order.
  template <typename Emit>
  void shade(const CameraBatch& batch, const Emit& emit) const;
};

template <typename Emit>
void VisualShading::shade(const CameraBatch& batch, const Emit& emit) const {
  const std::size_t count = batch.rays.size();
  BatchScratch& scratch = batch.scratch;
  scratch.rays.resize(count);  // at most one shadow ray per sample; cut to size below
  std::size_t shadow_rays = 0;
  scratch.ray_of_sample.assign(count, kNoShadowRay);
  scratch.weight.resize(count);     // cos(incidence), read only where there is a shadow ray
  scratch.light.resize(count);      // all the light but the sun's, read only at hits
  scratch.colour.resize(count);     // the reflectance, read only at hits
  scratch.footprint.resize(count);  // metres on the surface, read only at hits
  // Step 1: each hit's sky light, and one shadow ray toward the sun from every front hit
  // that faces it.
  for (std::size_t i = 0; i < count; ++i) {
    // The face id, read here and by the reflectance below.
    prefetch_patch_ahead(geometry, batch, i, &mesh::Patch::face_id);
    const rt::Hit& hit = batch.hits[i];
    if (!hit.hit()) continue;
    // The face's frame: its normal is every patch's normal (mesh::Patch::normal), read here
    // from the few faces rather than the many patches, whose other cache line the lookup
    // would miss for distant hits.
    const mesh::FaceFrame& face_frame = geometry.face_of_patch(hit.patch_id).frame;
    const Vec3& normal = face_frame.normal;
    // Camera rays are unit: the distance is in metres.
    const Vec3f& d = batch.rays[i].direction;
    const float cosine =
        std::abs(d.x * static_cast<float>(normal.x) + d.y * static_cast<float>(normal.y) +
                 d.z * static_cast<float>(normal.z));
    scratch.footprint[i] = hit.distance * spread / std::max(cosine, 1.0f / kMaxFootprintStretch);
    if (!hit.front) {
      scratch.light[i] = kBackFaceAmbient * ambient;
      continue;
    }
    // The sky view of an unobstructed plane tilted by beta is (1 + cos beta) / 2.
    scratch.light[i] = ambient * 0.5f * (1.0f + static_cast<float>(normal.z));
    if (!day) continue;
    const double c = dot(normal, sun);
    if (!(c > 0.0)) continue;
    scratch.weight[i] = static_cast<float>(c);
    // The hit point on the face's plane, in double precision from its face coordinates.
    const Vec3 point = face_frame.to_world(hit.face_uv_m);
    // Written in place, field by field (a Ray built on the stack and copied stalls on store
    // forwarding).
    rt::Ray& ray = scratch.rays[shadow_rays];
    ray.origin = to_float(point + normal * static_cast<double>(shadow_ray_offset_m(point)));
    ray.direction = sun_f;
    ray.t_min = 0.0f;
    ray.t_max = rt::kInfinity;
    scratch.ray_of_sample[i] = static_cast<std::uint32_t>(shadow_rays++);
  }
  scratch.rays.resize(shadow_rays);
  scratch.occluded.resize(shadow_rays);
  if (!scratch.rays.empty())
    tracer.occluded(scratch.rays, scratch.occluded, rt::Coherence::coherent);

  // Step 2: the reflectance at every hit, in a loop of its own: its texture fetches miss the
  // cache for distant walls, and a short loop body lets the processor overlap the misses of
  // neighbouring samples.
  for (std::size_t i = 0; i < count; ++i) {
    const rt::Hit& hit = batch.hits[i];
    if (hit.hit()) {
      scratch.colour[i] = appearance.reflectance(hit.patch_id, hit.face_uv_m,
                                                 settings.material_detail, scratch.footprint[i]);
    }
  }

  // Step 3: every sample's colour.
  for (std::size_t i = 0; i < count; ++i) {
    if (!batch.hits[i].hit()) {
      emit(i, sky_background(settings, to_double(batch.rays[i].direction)));
      continue;
    }
    float light = scratch.light[i];
    const std::uint32_t ray = scratch.ray_of_sample[i];
    if (ray != kNoShadowRay && scratch.occluded[ray] == 0) light += sun_scale * scratch.weight[i];
    emit(i, scratch.colour[i] * light * exposure);
  }
}

}  // namespace

Renderer::Renderer(const mesh::Mesh& mesh, const rt::RayTracer& tracer,
                   const materials::SurfaceTextures& textures)
    : mesh_(mesh), tracer_(tracer), appearance_(mesh, textures) {}

materials::Image Renderer::render_visual(const Camera& camera,
                                         const VisualSettings& settings) const {
  const CameraFrame frame(camera);
  require_samples(settings.samples_per_pixel);
  const VisualShading shading(mesh_, tracer_, appearance_, settings, camera);
  const int spp = settings.samples_per_pixel;
  // The image straight from each row of tiles' sums, without a film over the whole image
  // (16 bytes a pixel, cleared, added to and read back): the same bytes as accumulate_visual's
  // film and its to_srgb8, each pixel's samples summed from 0 in sample order, times
  // 1 / count (count = spp, exact in float).
  const float inverse_count = 1.0f / static_cast<float>(spp);
  materials::Image image(camera.width, camera.height);
  trace_camera_samples(frame, spp, settings.seed, tracer_, [&](const CameraBatch& batch) {
    // A batch's i is the same pixel at every sample of its row of tiles.
    std::vector<LinearRgb>& sums = batch.scratch.sums;
    if (batch.sample == 0) sums.assign(batch.rays.size(), LinearRgb{});
    shading.shade(batch, [&](std::size_t i, LinearRgb colour) { sums[i] += colour; });
    if (batch.sample + 1 < spp) return;
    const Srgb8Encoder encode;
    for (std::size_t i = 0; i < sums.size(); ++i) {
      image.set(batch.pixel_x[i], batch.pixel_y[i], encode(sums[i] * inverse_count));
    }
  });
  return image;
}

void Renderer::accumulate_visual(const Camera& camera, const VisualSettings& settings,
                                 ImageFilm& film) const {
  const CameraFrame frame(camera);
  require_samples(settings.samples_per_pixel);
  require_film_of(camera, film);
  const VisualShading shading(mesh_, tracer_, appearance_, settings, camera);
  trace_camera_samples(
      frame, settings.samples_per_pixel, settings.seed, tracer_, [&](const CameraBatch& batch) {
        UR_CHECK(film.contains_rows(batch.y0, batch.y1), "the batch's pixels are on the film");
        shading.shade(batch, [&](std::size_t i, LinearRgb colour) {
          film.add_unchecked(batch.pixel_x[i], batch.pixel_y[i], colour);
        });
      });
}

materials::Image Renderer::render_field(const Camera& camera,
                                        std::span<const double> element_values,
                                        const mesh::ElementTable& elements,
                                        const FieldSettings& settings) const {
  return render_field_image(camera, element_values, elements, settings).image;
}

FieldImage Renderer::render_field_image(const Camera& camera,
                                        std::span<const double> element_values,
                                        const mesh::ElementTable& elements,
                                        const FieldSettings& settings) const {
  const CameraFrame frame(camera);
  require_samples(settings.samples_per_pixel);
  require_field_inputs(mesh_, element_values, elements, settings);
  const int width = camera.width;
  const int height = camera.height;
  const auto spp = static_cast<std::size_t>(settings.samples_per_pixel);
  const auto view_shading = static_cast<float>(std::clamp(settings.view_shading, 0.0, 1.0));

  // Step 1: what every sample sees (the automatic range needs all of them before colouring).
  std::vector<FieldSample> samples(static_cast<std::size_t>(width) *
                                   static_cast<std::size_t>(height) * spp);
  trace_camera_samples(
      frame, settings.samples_per_pixel, settings.seed, tracer_, [&](const CameraBatch& batch) {
        for (std::size_t i = 0; i < batch.rays.size(); ++i) {
          prefetch_patch_ahead(mesh_, batch, i, &mesh::Patch::normal);
          const std::size_t pixel =
              static_cast<std::size_t>(batch.pixel_y[i]) * static_cast<std::size_t>(width) +
              static_cast<std::size_t>(batch.pixel_x[i]);
          samples[pixel * spp + static_cast<std::size_t>(batch.sample)] =
              field_sample(mesh_, batch.hits[i], batch.rays[i], elements, view_shading);
        }
      });

  // Step 2: the range.
  ValueRange range{0.0, 1.0};
  if (settings.range) {
    range = *settings.range;
  } else {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    const auto include = [&](double v) {
      if (!std::isfinite(v)) return;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    };
    if (settings.auto_range == AutoRange::visible) {
      for (const FieldSample& s : samples) {
        if (s.element < kBackFace) include(element_values[s.element]);
      }
    }
    // Nothing finite in view (or AutoRange::all): every element's value.
    if (!(lo <= hi)) {
      for (const double v : element_values) include(v);
    }
    if (lo <= hi) range = {lo, hi};
  }

  // Step 3: colour the samples and average them per pixel, straight into the image: the
  // same bytes as an ImageFilm's mean (the samples summed from 0 in sample order, times
  // 1 / count, count = spp exactly in float) without the film's memory traffic.
  FieldImage result{materials::Image(width, height), range};
  const float inverse_count = 1.0f / static_cast<float>(spp);
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    const Srgb8Encoder encode;
    for (int y = rows.begin(); y != rows.end(); ++y) {
      for (int x = 0; x < width; ++x) {
        const std::size_t pixel = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                  static_cast<std::size_t>(x);
        LinearRgb sum;
        for (std::size_t k = 0; k < spp; ++k) {
          sum += field_colour(samples[pixel * spp + k], element_values, range, settings.colour_map);
        }
        result.image.set(x, y, encode(sum * inverse_count));
      }
    }
  });

  if (settings.colour_bar) {
    draw_colour_bar(result.image,
                    ColourBar{settings.colour_map, range, settings.label, settings.unit});
  }
  return result;
}

void Renderer::accumulate_field(const Camera& camera, std::span<const double> element_values,
                                const mesh::ElementTable& elements, const FieldSettings& settings,
                                ImageFilm& film) const {
  const CameraFrame frame(camera);
  require_samples(settings.samples_per_pixel);
  require_film_of(camera, film);
  require_field_inputs(mesh_, element_values, elements, settings);
  if (!settings.range) throw std::invalid_argument("accumulate_field needs the colour range");
  const ValueRange range = *settings.range;
  const auto view_shading = static_cast<float>(std::clamp(settings.view_shading, 0.0, 1.0));
  trace_camera_samples(
      frame, settings.samples_per_pixel, settings.seed, tracer_, [&](const CameraBatch& batch) {
        UR_CHECK(film.contains_rows(batch.y0, batch.y1), "the batch's pixels are on the film");
        for (std::size_t i = 0; i < batch.rays.size(); ++i) {
          prefetch_patch_ahead(mesh_, batch, i, &mesh::Patch::normal);
          const FieldSample sample =
              field_sample(mesh_, batch.hits[i], batch.rays[i], elements, view_shading);
          film.add_unchecked(batch.pixel_x[i], batch.pixel_y[i],
                             field_colour(sample, element_values, range, settings.colour_map));
        }
      });
}

}  // namespace urbanray::render
