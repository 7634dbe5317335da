// The camera-ray traversal shared by every render mode: pixels in 4 x 4 tiles, one batch per
// row of tiles and sample index traced with one coherent intersect call, rows of tiles in
// parallel (TBB). Every sample's position depends only on (seed, pixel, sample index), and
// every pixel is written by one task, so a render is the same for a seed whatever the
// number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "render/camera.h"
#include "render/srgb.h"
#include "rt/ray.h"
#include "rt/ray_tracer.h"

namespace urbanray::render {

inline constexpr int kTileSize = 4;

// Sample `sample` of samples_per_pixel in pixel (x, y): an offset in [0, 1)^2. The first
// k^2 samples (k = floor(sqrt(samples_per_pixel))) are one jittered point in each cell of a
// k x k grid over the pixel (stratified sampling: Pharr, Jakob & Humphreys, Physically Based
// Rendering, 3rd ed., section 7.3), the rest uniform in the pixel. The random numbers come
// from SplitMix64 (Steele, Lea & Flood 2014) of (seed, pixel, sample).
Vec2 pixel_sample_offset(std::uint64_t seed, int x, int y, int sample, int samples_per_pixel,
                         int image_width);

// Per-sample and secondary-ray buffers of a consumer (the visual shading's shadow rays toward
// the sun), kept with the batch and reused for every batch of the same task, so that batches
// allocate nothing once the first has sized them. Contents are the consumer's; the traversal
// never reads them.
struct BatchScratch {
  std::vector<rt::Ray> rays;                 // secondary rays
  std::vector<std::uint8_t> occluded;        // per secondary ray
  std::vector<std::uint32_t> ray_of_sample;  // per sample: its secondary ray
  std::vector<float> weight;                 // per sample
  std::vector<float> light;                  // per sample
  std::vector<LinearRgb> colour;             // per sample
  std::vector<float> footprint;              // per sample
  std::vector<LinearRgb> sums;               // per sample, over the row's samples
};

// One batch: a row of tiles at one sample index, listed tile by tile (left to right), pixels
// row-major inside each tile.
struct CameraBatch {
  int sample = 0;            // the sample index of every ray in the batch
  int y0 = 0, y1 = 0;        // the image rows [y0, y1) of the batch's row of tiles
  std::vector<int> pixel_x;  // per ray
  std::vector<int> pixel_y;
  std::vector<rt::Ray> rays;
  std::vector<rt::Hit> hits;
  mutable BatchScratch scratch;  // the consumer's
};

// Traces samples_per_pixel (>= 1) samples of every pixel and hands each traced batch to
// consume, on the thread that traced it. consume is called concurrently for different rows
// of tiles (never for the same pixels at once); within a row, in increasing sample index.
void trace_camera_samples(const CameraFrame& frame, int samples_per_pixel, std::uint64_t seed,
                          const rt::RayTracer& tracer,
                          const std::function<void(const CameraBatch&)>& consume);

}  // namespace urbanray::render
