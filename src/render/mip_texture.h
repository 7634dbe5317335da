// A texture with its mipmap (L. Williams, "Pyramidal parametrics", SIGGRAPH 1983): level 0 is
// the image decoded to linear RGB, each further level half as wide and high (rounded down, at
// least 1) down to one texel, each texel the mean of the 2 x 2 (3 at an odd edge) texels below
// it, averaged in linear light. A lookup takes the level whose texels are about the size of
// the ray's footprint on the surface (render/renderer.cpp: ray cones), so that a distant wall
// shows its texture's mean instead of one texel picked at random per pixel: no aliasing, and
// the few texels of the small levels stay in the cache.
#pragma once

#include <cmath>
#include <vector>

#include "materials/image.h"
#include "render/srgb.h"

namespace urbanray::render {

class MipTexture {
 public:
  // The image's texels decoded from sRGB and multiplied by `scale`. The image must not be
  // empty.
  explicit MipTexture(const materials::Image& image, float scale = 1.0f);

  int level_count() const { return static_cast<int>(levels_.size()); }
  int width(int level) const { return levels_[static_cast<std::size_t>(level)].width; }
  int height(int level) const { return levels_[static_cast<std::size_t>(level)].height; }
  // Texel (x, y) of a level, x to the right, y down from the top row (as materials::Image).
  LinearRgb texel(int level, int x, int y) const {
    const Level& l = levels_[static_cast<std::size_t>(level)];
    return l.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(l.width) +
                    static_cast<std::size_t>(x)];
  }

  // The level for a footprint `texels` level-0 texels wide: round(log2(texels)), the nearest
  // level as OpenGL's NEAREST_MIPMAP_NEAREST picks it, within [0, level_count() - 1]; 0 for a
  // footprint up to sqrt(2) texels (and for 0 or NaN).
  int level_for(float texels) const {
    if (!(texels > 1.41421356f)) return 0;
    // floor(log2(texels sqrt(2))) from the float's exponent: texels sqrt(2) > 2 here.
    const int level = std::ilogb(texels * 1.41421356f);
    return level < last_level_ ? level : last_level_;
  }

  // Nearest texel of level `level` at texture coordinates (s, t) in [0, 1] (clamped), t up
  // from the bottom row, as materials::Image::nearest.
  LinearRgb nearest(double s, double t, int level) const {
    const Level& l = levels_[static_cast<std::size_t>(level)];
    return at(l, index(clamp01(s), l.width), l.height - 1 - index(clamp01(t), l.height));
  }
  // As nearest, s and t wrapping (tiling), as materials::Image::nearest_tiled.
  LinearRgb nearest_tiled(double s, double t, int level) const {
    const Level& l = levels_[static_cast<std::size_t>(level)];
    return at(l, index(s - std::floor(s), l.width),
              l.height - 1 - index(t - std::floor(t), l.height));
  }

 private:
  struct Level {
    int width = 0;
    int height = 0;
    std::vector<LinearRgb> texels;  // row-major, top row first
  };

  static double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }
  // The texel of a coordinate in [0, 1] (1, and NaN, give the last and the first texel).
  static int index(double coordinate, int size) {
    const double scaled = coordinate * size;
    if (!(scaled >= 0.0)) return 0;
    const int i = static_cast<int>(scaled);
    return i < size ? i : size - 1;
  }
  static LinearRgb at(const Level& l, int x, int y) {
    return l.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(l.width) +
                    static_cast<std::size_t>(x)];
  }

  std::vector<Level> levels_;
  int last_level_ = 0;
};

}  // namespace urbanray::render
