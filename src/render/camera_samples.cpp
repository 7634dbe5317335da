#include "render/camera_samples.h"

#include <algorithm>
#include <cmath>
#include <new>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/check.h"
#include "core/split_mix64.h"

namespace urbanray::render {
namespace {

// floor(sqrt(n)), guarded against the rounding of sqrt.
int strata_of(int samples_per_pixel) {
  int strata = static_cast<int>(std::sqrt(static_cast<double>(samples_per_pixel)));
  while ((strata + 1) * (strata + 1) <= samples_per_pixel) ++strata;
  while (strata * strata > samples_per_pixel) --strata;
  return strata;
}

// pixel_sample_offset with floor(sqrt(samples_per_pixel)) given, for the traversal's loop.
Vec2 sample_offset(std::uint64_t seed_key, int x, int y, int sample, int samples_per_pixel,
                   int strata, int image_width) {
  const std::uint64_t pixel =
      static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(image_width) +
      static_cast<std::uint64_t>(x);
  const std::uint64_t key =
      split_mix64_mix(seed_key ^ (pixel * static_cast<std::uint64_t>(samples_per_pixel) +
                                  static_cast<std::uint64_t>(sample)));
  const double u1 = unit_interval(key);
  const double u2 = unit_interval(split_mix64_mix(key));
  // One stratum (and the samples past the strata) is the uniform point itself.
  if (strata == 1 || sample >= strata * strata) return {u1, u2};
  const double cell_x = sample % strata;
  const double cell_y = sample / strata;
  // min(): (cell + u) / k rounds to 1.0 for u just under 1 only in exotic cases; keep [0, 1).
  return {std::min((cell_x + u1) / strata, std::nextafter(1.0, 0.0)),
          std::min((cell_y + u2) / strata, std::nextafter(1.0, 0.0))};
}

}  // namespace

Vec2 pixel_sample_offset(std::uint64_t seed, int x, int y, int sample, int samples_per_pixel,
                         int image_width) {
  return sample_offset(split_mix64_mix(seed), x, y, sample, samples_per_pixel,
                       strata_of(samples_per_pixel), image_width);
}

void trace_camera_samples(const CameraFrame& frame, int samples_per_pixel, std::uint64_t seed,
                          const rt::RayTracer& tracer,
                          const std::function<void(const CameraBatch&)>& consume) {
  UR_CHECK_GE(samples_per_pixel, 1, "at least one sample per pixel");
  const int width = frame.camera().width;
  const int height = frame.camera().height;
  const int tile_rows = (height + kTileSize - 1) / kTileSize;
  const std::uint64_t seed_key = split_mix64_mix(seed);
  const int strata = strata_of(samples_per_pixel);
  tbb::parallel_for(
      tbb::blocked_range<int>(0, tile_rows, 1), [&](const tbb::blocked_range<int>& rows) {
        // One batch per task: its buffers (and the consumer's) are sized by the first row and
        // reused for the others.
        CameraBatch batch;
        for (int tile_row = rows.begin(); tile_row != rows.end(); ++tile_row) {
          const int y0 = tile_row * kTileSize;
          const int y1 = std::min(height, y0 + kTileSize);
          const std::size_t count =
              static_cast<std::size_t>(width) * static_cast<std::size_t>(y1 - y0);
          batch.y0 = y0;
          batch.y1 = y1;
          batch.pixel_x.resize(count);
          batch.pixel_y.resize(count);
          batch.rays.resize(count);
          // Every backend writes every hit: no need to clear them.
          batch.hits.resize(count);
          // The pixels, tile by tile, row-major inside each tile.
          std::size_t i = 0;
          for (int x0 = 0; x0 < width; x0 += kTileSize) {
            const int x1 = std::min(width, x0 + kTileSize);
            for (int y = y0; y < y1; ++y) {
              for (int x = x0; x < x1; ++x, ++i) {
                batch.pixel_x[i] = x;
                batch.pixel_y[i] = y;
              }
            }
          }
          for (int sample = 0; sample < samples_per_pixel; ++sample) {
            batch.sample = sample;
            for (std::size_t k = 0; k < count; ++k) {
              const int x = batch.pixel_x[k];
              const int y = batch.pixel_y[k];
              // Constructed in place from the returned ray (guaranteed copy elision): a copy from a
              // temporary stalls on store forwarding, its 16-byte loads reading back the narrower
              // stores that wrote the ray (measured: about 4% of a frame).
              ::new (&batch.rays[k]) rt::Ray(frame.ray(
                  x, y, sample_offset(seed_key, x, y, sample, samples_per_pixel, strata, width)));
            }
            tracer.intersect(batch.rays, batch.hits, rt::Coherence::coherent);
            consume(batch);
          }
        }
      });
}

}  // namespace urbanray::render
