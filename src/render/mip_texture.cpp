#include "render/mip_texture.h"

#include <algorithm>

#include "core/check.h"

namespace urbanray::render {
namespace {

// The source texels [first, end) of destination texel i along an axis of `size` texels halved
// to `half`: 2i and 2i + 1, the last destination texel also taking an odd size's last texel.
struct Span {
  int first;
  int end;
};
Span source_span(int i, int size, int half) {
  if (size == 1) return {0, 1};
  const int first = 2 * i;
  return {first, i == half - 1 ? size : first + 2};
}

}  // namespace

MipTexture::MipTexture(const materials::Image& image, float scale) {
  UR_CHECK(!image.empty(), "a texture has texels");
  Level base;
  base.width = image.width();
  base.height = image.height();
  base.texels.reserve(static_cast<std::size_t>(base.width) * static_cast<std::size_t>(base.height));
  for (int y = 0; y < base.height; ++y) {
    for (int x = 0; x < base.width; ++x) {
      const materials::Rgb8 texel = image.at(x, y);
      base.texels.push_back(LinearRgb{linear_from_srgb8(texel.r), linear_from_srgb8(texel.g),
                                      linear_from_srgb8(texel.b)} *
                            scale);
    }
  }
  levels_.push_back(std::move(base));
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const Level& below = levels_.back();
    Level next;
    next.width = std::max(1, below.width / 2);
    next.height = std::max(1, below.height / 2);
    next.texels.reserve(static_cast<std::size_t>(next.width) *
                        static_cast<std::size_t>(next.height));
    for (int y = 0; y < next.height; ++y) {
      const Span rows = source_span(y, below.height, next.height);
      for (int x = 0; x < next.width; ++x) {
        const Span columns = source_span(x, below.width, next.width);
        LinearRgb sum;
        for (int sy = rows.first; sy < rows.end; ++sy) {
          for (int sx = columns.first; sx < columns.end; ++sx) sum += at(below, sx, sy);
        }
        const int count = (rows.end - rows.first) * (columns.end - columns.first);
        next.texels.push_back(sum * (1.0f / static_cast<float>(count)));
      }
    }
    levels_.push_back(std::move(next));
  }
  last_level_ = static_cast<int>(levels_.size()) - 1;
}

}  // namespace urbanray::render
