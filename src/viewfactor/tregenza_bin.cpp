#include "viewfactor/tregenza_bin.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/angles.h"
#include "core/check.h"

namespace urbanray::viewfactor {
namespace {

constexpr std::size_t kBandCount = 8;
constexpr std::array<std::uint32_t, kBandCount> kPerBand{30, 30, 24, 24, 18, 12, 6, 1};

constexpr std::array<std::uint32_t, kBandCount> first_patch_of_bands() {
  std::array<std::uint32_t, kBandCount> first{};
  for (std::size_t b = 1; b < kBandCount; ++b) first[b] = first[b - 1] + kPerBand[b - 1];
  return first;
}
constexpr std::array<std::uint32_t, kBandCount> kFirstOfBand = first_patch_of_bands();

// Patches per radian of azimuth in each band.
constexpr std::array<double, kBandCount> patches_per_radian() {
  std::array<double, kBandCount> scale{};
  for (std::size_t b = 0; b < kBandCount; ++b) {
    scale[b] = static_cast<double>(kPerBand[b]) / (2.0 * std::numbers::pi);
  }
  return scale;
}
constexpr std::array<double, kBandCount> kPatchesPerRadian = patches_per_radian();

// z = sin(altitude) at the lower edge of bands 1..7 (12, 24, ..., 84 degrees).
std::array<double, kBandCount - 1> band_edge_sines() {
  std::array<double, kBandCount - 1> sines{};
  for (std::size_t b = 1; b < kBandCount; ++b) {
    sines[b - 1] = std::sin(radians(12.0 * static_cast<double>(b)));
  }
  return sines;
}
const std::array<double, kBandCount - 1> kBandEdgeSine = band_edge_sines();

// Raw z this close to a band edge takes the exact path: normalising moves z by at most
// 5e-7 (|direction|^2 within 1e-6 of 1), and after it tregenza_patch_of's altitude is within
// ~1e-15 of exact while asin's slope is >= 1.
constexpr double kBandEdgeMargin = 2e-6;
constexpr double kUnitTolerance = 1e-6;  // on |direction|^2 - 1
// Likewise in azimuth, in units of a patch width (>= 12 degrees): 2.1e-4 rad or more,
// against the arctangent's 1e-5 rad (and as much again from clamping it at pi/4).
constexpr double kAzimuthEdgeMargin = 1e-3;

// z in [0, 1] looked up in kZBuckets equal buckets: the band at the bucket's bottom and the
// band edge inside the bucket, if any (+infinity if none; the buckets are narrower than the
// bands, so at most one edge falls in each).
constexpr std::size_t kZBuckets = 1024;
struct ZBucket {
  double edge;
  std::uint32_t band_below_edge;
};
std::array<ZBucket, kZBuckets + 1> make_z_buckets() {
  std::array<ZBucket, kZBuckets + 1> buckets{};
  std::size_t band = 0;
  for (std::size_t i = 0; i <= kZBuckets; ++i) {
    const double top = static_cast<double>(i + 1) / static_cast<double>(kZBuckets);
    ZBucket& bucket = buckets[i];
    bucket.band_below_edge = static_cast<std::uint32_t>(band);
    bucket.edge = std::numeric_limits<double>::infinity();
    if (band + 1 < kBandCount && kBandEdgeSine[band] < top) {
      bucket.edge = kBandEdgeSine[band];
      ++band;
    }
  }
  return buckets;
}
const std::array<ZBucket, kZBuckets + 1> kZBucketTable = make_z_buckets();

// arctan(t) for t in [0, 1] within 1e-5 (Abramowitz & Stegun 1964, 4.4.49).
double arctan_unit(double t) {
  const double t2 = t * t;
  return t *
         (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
}

}  // namespace

std::uint32_t tregenza_patch_of(const Vec3& direction) {
  // A NaN would pass the clamps below and index past the band table.
  UR_CHECK(std::isfinite(direction.x) && std::isfinite(direction.y) && std::isfinite(direction.z),
           "a finite direction");
  const double altitude_deg = std::asin(std::clamp(direction.z, -1.0, 1.0)) * kDegreesPerRadian;
  const auto band = static_cast<std::size_t>(std::clamp(std::floor(altitude_deg / 12.0), 0.0, 7.0));
  std::uint32_t first = 0;
  for (std::size_t b = 0; b < band; ++b) first += kPerBand[b];
  const std::uint32_t count = kPerBand[band];
  if (count == 1) return first;
  // Azimuth clockwise from north in [0, 360).
  double azimuth_deg = std::atan2(direction.x, direction.y) * kDegreesPerRadian;
  if (azimuth_deg < 0.0) azimuth_deg += 360.0;
  const double width_deg = 360.0 / static_cast<double>(count);
  // Patch 0 spans [-width/2, width/2): shift by half a patch before dividing.
  const auto k =
      static_cast<std::uint32_t>(std::floor((azimuth_deg + 0.5 * width_deg) / width_deg));
  return first + k % count;
}

std::uint32_t tregenza_patch_of_ray(const Vec3& direction) {
  const double x = direction.x;
  const double y = direction.y;
  const double z = direction.z;
  // Band: the bucket of z, and whether z is above the bucket's edge.
  const double length_squared = x * x + y * y + z * z;
  const double clamped_z = std::clamp(z, 0.0, 1.0);
  const ZBucket& bucket =
      kZBucketTable[static_cast<std::size_t>(clamped_z * static_cast<double>(kZBuckets))];
  const bool above_edge = z > bucket.edge;
  const std::size_t band = bucket.band_below_edge + (above_edge ? 1u : 0u);
  const std::uint32_t count = kPerBand[band];
  // Azimuth clockwise from north in [0, 2 pi), without branches: the arctangent of the smaller
  // over the larger of |x|, |y| (from north if |y| is the larger, else from east), then the
  // octant's reflections by sign (copysign(a, s) picks a or -a by the sign of s).
  constexpr double kPi = std::numbers::pi;
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const double larger = std::max(ax, ay);
  // (At the zenith, x = y = 0: 0 / tiny, and the exact path below.) The arctangent can pass
  // pi/4 by its 1e-5 error at 1: clamped, so that pi/4 - angle >= 0 below.
  const double ratio = std::min(ax, ay) / std::max(larger, std::numeric_limits<double>::min());
  const double angle = std::min(arctan_unit(ratio), 0.25 * kPi);
  const double from_north = 0.25 * kPi - std::copysign(0.25 * kPi - angle, ay - ax);
  const double half_turn = 0.5 * kPi - std::copysign(0.5 * kPi - from_north, y);
  const double azimuth = kPi - std::copysign(kPi - half_turn, x);
  // Position in patch widths, shifted by half a patch so that patch k spans [k, k + 1).
  // Bounded to [0, 64] (std::max sends NaN from a non-finite direction to 0), so that the
  // truncation below is defined; such directions take the exact path anyway.
  const double position = std::min(std::max(0.0, azimuth * kPatchesPerRadian[band] + 0.5), 64.0);
  const auto whole = static_cast<std::uint32_t>(position);  // position >= 0: the floor
  const double fraction = position - static_cast<double>(whole);
  const bool near_edge =
      std::abs(z - bucket.edge) < kBandEdgeMargin ||
      (count > 1 && (fraction < kAzimuthEdgeMargin || fraction > 1.0 - kAzimuthEdgeMargin));
  if (near_edge || !(std::abs(length_squared - 1.0) < kUnitTolerance) || larger == 0.0) {
    return tregenza_patch_of(normalize(direction));
  }
  const std::uint32_t k = whole >= count ? whole - count : whole;
  return kFirstOfBand[band] + (count > 1 ? k : 0u);
}

}  // namespace urbanray::viewfactor
