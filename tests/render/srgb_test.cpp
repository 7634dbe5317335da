// The sRGB transfer function (IEC 61966-2-1) and the film that averages samples.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "render/image_film.h"
#include "render/srgb.h"

namespace urbanray::render {
namespace {

TEST(Srgb, ExactValues) {
  EXPECT_EQ(srgb8_from_linear(0.0), 0);
  EXPECT_EQ(srgb8_from_linear(1.0), 255);
  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357; x 255 = 187.52.
  EXPECT_NEAR(srgb_encode(0.5), 0.7353569830524495, 1e-15);
  EXPECT_EQ(srgb8_from_linear(0.5), 188);
  // The linear segment: 12.92 x.
  EXPECT_DOUBLE_EQ(srgb_encode(0.001), 0.01292);
  EXPECT_DOUBLE_EQ(srgb_decode(0.02), 0.02 / 12.92);
  // Out of range clamps; NaN is black.
  EXPECT_EQ(srgb8_from_linear(-1.0), 0);
  EXPECT_EQ(srgb8_from_linear(7.0), 255);
  EXPECT_EQ(srgb8_from_linear(std::nan("")), 0);
}

TEST(Srgb, DecodeInvertsEncodeAndBytesRoundTrip) {
  for (int i = 0; i <= 1000; ++i) {
    const double x = i / 1000.0;
    EXPECT_NEAR(srgb_decode(srgb_encode(x)), x, 1e-12);
  }
  for (int v = 0; v < 256; ++v) {
    EXPECT_EQ(srgb8_from_linear(linear_from_srgb8(static_cast<std::uint8_t>(v))), v);
  }
  EXPECT_EQ(linear_from_srgb8(0), 0.0f);
  EXPECT_EQ(linear_from_srgb8(255), 1.0f);
  // The two pieces meet: 12.92 x 0.0031308 = 0.04045 to 5 digits (the standard's rounding).
  EXPECT_NEAR(srgb_encode(0.0031308), 0.04045, 1e-5);
}

TEST(Srgb, TheByteTableIsTheFormula) {
  std::mt19937_64 random(20261212);
  for (int i = 0; i < 200000; ++i) {
    // Uniform in [-0.1, 1.1), and small values on a log scale, where the linear piece is.
    const double x = i % 2 == 0
                         ? -0.1 + 1.2 * static_cast<double>(random() >> 11) * 0x1.0p-53
                         : std::pow(10.0, -6.0 * static_cast<double>(random() >> 11) * 0x1.0p-53);
    ASSERT_EQ(srgb8_from_linear(x), std::lround(255.0 * srgb_encode(x))) << x;
  }
}

// The byte lookup's edges: on both sides of every threshold between bytes (where the
// formula's byte changes) and of every bucket start of its table, it gives the formula's byte.
TEST(Srgb, TheByteTableIsTheFormulaAtEveryEdge) {
  const auto check = [](double x) {
    for (const double y : {std::nextafter(x, 0.0), x, std::nextafter(x, 1.0)}) {
      ASSERT_EQ(srgb8_from_linear(y), std::lround(255.0 * srgb_encode(y))) << y;
    }
  };
  const Srgb8Tables& tables = Srgb8Tables::get();
  for (int b = 0; b < 255; ++b) check(tables.thresholds[static_cast<std::size_t>(b)]);
  for (int i = 0; i <= Srgb8Tables::kBuckets; ++i)
    check(static_cast<double>(i) / Srgb8Tables::kBuckets);
  // The largest value below 1 and the smallest above 0.
  EXPECT_EQ(srgb8_from_linear(std::nextafter(1.0, 0.0)), 255);
  EXPECT_EQ(srgb8_from_linear(std::numeric_limits<double>::denorm_min()), 0);
  EXPECT_EQ(srgb8_from_linear(std::numeric_limits<double>::infinity()), 255);
}

TEST(ImageFilm, PixelsAreTheMeanOfTheirSamples) {
  ImageFilm film(3, 2);
  film.add(2, 1, {0.2f, 0.4f, 1.0f});
  film.add(2, 1, {0.4f, 0.0f, 1.0f});
  film.add(0, 0, {0.5f, 0.5f, 0.5f});
  EXPECT_NEAR(film.pixel(2, 1).r, 0.3f, 1e-7);
  EXPECT_NEAR(film.pixel(2, 1).g, 0.2f, 1e-7);
  EXPECT_EQ(film.pixel(2, 1).b, 1.0f);
  EXPECT_EQ(film.pixel(1, 0), (LinearRgb{}));
  const materials::Image image = film.to_srgb8();
  ASSERT_EQ(image.width(), 3);
  ASSERT_EQ(image.height(), 2);
  EXPECT_EQ(image.at(0, 0), (materials::Rgb8{188, 188, 188}));
  EXPECT_EQ(image.at(2, 1).b, 255);
  EXPECT_EQ(image.at(1, 1), (materials::Rgb8{0, 0, 0}));
}

}  // namespace
}  // namespace urbanray::render
