// The film of a render: per pixel, the sum of linear RGB samples and their count, so a pixel's
// value is the mean of its samples (a box filter), turned into an 8-bit sRGB image at the end.
#pragma once

#include <cstddef>
#include <vector>

#include "materials/image.h"
#include "render/srgb.h"

namespace urbanray::render {

class ImageFilm {
 public:
  ImageFilm(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  // Adds one sample to pixel (x, y). Not synchronised: concurrent callers must write
  // different pixels.
  void add(int x, int y, LinearRgb sample);
  // As add, without checking that (x, y) is inside the film: for the renderer's inner loops,
  // which check their pixels' range once per batch (contains_rows).
  void add_unchecked(int x, int y, LinearRgb sample) {
    const std::size_t i = index(x, y);
    sums_[i] += sample;
    counts_[i] += 1.0f;
  }
  // Whether rows [y0, y1) of the film's whole width are inside it.
  bool contains_rows(int y0, int y1) const { return 0 <= y0 && y0 <= y1 && y1 <= height_; }
  // The mean of the pixel's samples (black without any).
  LinearRgb pixel(int x, int y) const;
  // Every pixel's mean through srgb8_from_linear (clipped to [0, 1]); rows in parallel.
  materials::Image to_srgb8() const;

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }
  LinearRgb mean(std::size_t i) const {
    return counts_[i] == 0.0f ? LinearRgb{} : sums_[i] * (1.0f / counts_[i]);
  }

  int width_ = 0, height_ = 0;
  std::vector<LinearRgb> sums_;
  std::vector<float> counts_;
};

}  // namespace urbanray::render
