#include "render/srgb.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace urbanray::render {

double srgb_encode(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double srgb_decode(double encoded) {
  const double c = std::clamp(encoded, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

namespace {

long srgb8_by_formula(double linear) { return std::lround(255.0 * srgb_encode(linear)); }

}  // namespace

const Srgb8Tables& Srgb8Tables::get() {
  static const Srgb8Tables tables = [] {
    Srgb8Tables t;
    // Each threshold by bisection down to adjacent doubles.
    for (int b = 1; b <= 255; ++b) {
      double lo = 0.0;  // formula(lo) < b
      double hi = 1.0;  // formula(hi) >= b
      while (true) {
        const double mid = lo + 0.5 * (hi - lo);
        if (mid <= lo || mid >= hi) break;
        (srgb8_by_formula(mid) >= b ? hi : lo) = mid;
      }
      t.thresholds[static_cast<std::size_t>(b - 1)] = hi;
    }
    t.thresholds[255] = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kBuckets; ++i) {
      // i / kBuckets is exact (a power of two).
      const double start = static_cast<double>(i) / kBuckets;
      const double end = static_cast<double>(i + 1) / kBuckets;
      const auto first = std::upper_bound(t.thresholds.begin(), t.thresholds.end(), start);
      UR_CHECK(first + 1 == t.thresholds.end() || first[1] >= end,
               "at most one sRGB byte threshold inside a bucket");
      t.first_byte[static_cast<std::size_t>(i)] =
          static_cast<std::uint8_t>(first - t.thresholds.begin());
    }
    return t;
  }();
  return tables;
}

materials::Rgb8 Srgb8Encoder::operator()(const LinearRgb& colour) const {
  // Packed into an integer and unpacked by shifts, which GCC keeps in registers.
  const std::uint32_t packed = std::uint32_t{(*this)(colour.r)} |
                               std::uint32_t{(*this)(colour.g)} << 8 |
                               std::uint32_t{(*this)(colour.b)} << 16;
  return {static_cast<std::uint8_t>(packed), static_cast<std::uint8_t>(packed >> 8),
          static_cast<std::uint8_t>(packed >> 16)};
}

std::uint8_t srgb8_from_linear(double linear) { return Srgb8Encoder()(linear); }

float linear_from_srgb8(std::uint8_t value) {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = static_cast<float>(srgb_decode(i / 255.0));
    return t;
  }();
  return table[value];
}

}  // namespace urbanray::render
