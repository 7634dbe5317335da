// The sRGB transfer function, exactly as IEC 61966-2-1:1999 defines it: images (textures,
// colour-map tables, PNG output) are sRGB-encoded; all shading and averaging is done on
// linear values in between.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "materials/image.h"

namespace urbanray::render {

// Linear RGB, each channel >= 0 (1 = the display's white; more is clipped on output).
struct LinearRgb {
  float r = 0.0f, g = 0.0f, b = 0.0f;

  constexpr LinearRgb operator+(const LinearRgb& o) const { return {r + o.r, g + o.g, b + o.b}; }
  constexpr LinearRgb operator*(float s) const { return {r * s, g * s, b * s}; }
  constexpr LinearRgb operator*(const LinearRgb& o) const { return {r * o.r, g * o.g, b * o.b}; }
  constexpr LinearRgb& operator+=(const LinearRgb& o) {
    r += o.r;
    g += o.g;
    b += o.b;
    return *this;
  }
  constexpr bool operator==(const LinearRgb&) const = default;
};

// IEC 61966-2-1: encoded = 12.92 linear for linear <= 0.0031308, else
// 1.055 linear^(1/2.4) - 0.055. linear is clamped to [0, 1] first.
double srgb_encode(double linear);
// The inverse: linear = encoded / 12.92 for encoded <= 0.04045, else
// ((encoded + 0.055) / 1.055)^2.4. encoded is clamped to [0, 1] first.
double srgb_decode(double encoded);

// The tables behind Srgb8Encoder: thresholds[b - 1] = the smallest double x with
// round(255 srgb_encode(x)) >= b (b = 1 ... 255; thresholds[255] = infinity, a sentinel), and
// first_byte[i] = the number of thresholds <= i / kBuckets. Built once (srgb.cpp).
struct Srgb8Tables {
  static constexpr int kBuckets = 4096;
  std::array<double, 256> thresholds{};
  std::array<std::uint8_t, kBuckets> first_byte{};

  static const Srgb8Tables& get();
};

// An 8-bit channel: round(255 srgb_encode(linear)) (0 -> 0, 1 -> 255, 0.5 -> 188), exactly,
// without a pow: the number of thresholds <= linear. The formula is monotone, so that count
// is its byte. Thresholds are at least 1/3,295 apart (sRGB's steepest slope is the linear
// piece's 255 x 12.92 bytes per unit), more than a bucket's 1/4,096, so the count is the
// bucket's first byte plus one if linear reaches the next threshold. NaN gives 0.
// Construct once for a loop over many values (it looks the tables up).
class Srgb8Encoder {
 public:
  Srgb8Encoder() : tables_(Srgb8Tables::get()) {}
  std::uint8_t operator()(double linear) const {
    if (!(linear > 0.0)) return 0;  // also NaN
    if (linear >= 1.0) return 255;
    // floor(linear kBuckets) is the bucket (exact: a multiplication by a power of two).
    const std::size_t byte =
        tables_.first_byte[static_cast<std::size_t>(linear * Srgb8Tables::kBuckets)];
    return static_cast<std::uint8_t>(byte + (tables_.thresholds[byte] <= linear ? 1 : 0));
  }
  // The three channels. Out of line (srgb.cpp), which returns the bytes in a register: built
  // inline, GCC assembles the three computed bytes with byte stores to the stack and reads
  // them back with one wider load for Image::set, which stalls on store forwarding
  // (measured: about 3% of a 1280x720 frame).
  materials::Rgb8 operator()(const LinearRgb& colour) const;

 private:
  const Srgb8Tables& tables_;
};

// Srgb8Encoder()(linear).
std::uint8_t srgb8_from_linear(double linear);
// srgb_decode(value / 255), from a 256-entry table.
float linear_from_srgb8(std::uint8_t value);

}  // namespace urbanray::render
