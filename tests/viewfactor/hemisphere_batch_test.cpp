// The vector kernels of HemisphereBatch give bit for bit the rays of the scalar code and the
// exact Tregenza patches of their directions, and the scalar loops give the directions of
// stratified_cosine_direction: on random and axis-aligned frames, stratified and partly
// stratified ray counts, millions of rays.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "viewfactor/hemisphere_batch.h"
#include "viewfactor/hemisphere_sampling.h"
#include "viewfactor/tregenza_bin.h"

namespace urbanray::viewfactor {
namespace {

struct Frame {
  Vec3 tangent, bitangent, normal;
};

// Random right-handed frames (fixed seed), and the axis-aligned frames of walls and roofs,
// whose zero components make exact zeros and signed zeros in the directions.
std::vector<Frame> test_frames() {
  std::vector<Frame> frames{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                            {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
                            {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                            {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
                            {{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}};
  std::mt19937_64 rng(42);
  std::normal_distribution<double> gauss;
  while (frames.size() < 400) {
    const Vec3 normal = normalize(Vec3{gauss(rng), gauss(rng), gauss(rng)});
    const Vec3 helper = std::abs(normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 tangent = normalize(cross(helper, normal));
    frames.push_back({tangent, cross(normal, tangent), normal});
  }
  return frames;
}

bool same_bits(const rt::Ray& a, const rt::Ray& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(HemisphereBatch, ScalarLoopGivesTheDirectionsOfStratifiedCosineDirection) {
  for (const int count : {1, 3, 16, 20, 64}) {
    const HemisphereStrata strata(count);
    for (std::uint64_t point = 0; point < 50; ++point) {
      const Frame f = test_frames()[point % 7];
      RandomStream loop_rng(3, kHemisphereStream, point);
      RandomStream one_rng(3, kHemisphereStream, point);
      strata.for_each_direction(
          loop_rng, f.tangent, f.bitangent, f.normal, [&](int r, const Vec3& direction) {
            const Vec3 expected =
                stratified_cosine_direction(r, count, one_rng, f.tangent, f.bitangent, f.normal);
            EXPECT_EQ(std::memcmp(&direction, &expected, sizeof expected), 0)
                << "count " << count << " ray " << r;
          });
    }
  }
}

TEST(HemisphereBatch, VectorKernelsGiveTheScalarRaysBitForBit) {
  const std::vector<Frame> frames = test_frames();
  for (const auto kernel : {HemisphereBatch::Kernel::avx2, HemisphereBatch::Kernel::avx512}) {
    if (!HemisphereBatch::runs_on_this_cpu(kernel)) continue;
    for (const int count : {1, 2, 7, 16, 37, 64, 100}) {
      const HemisphereBatch fast(count, kernel);
      const HemisphereBatch scalar(count, HemisphereBatch::Kernel::scalar);
      std::vector<rt::Ray> expected(static_cast<std::size_t>(count));
      std::vector<rt::Ray> actual(static_cast<std::size_t>(count));
      std::vector<std::uint8_t> expected_patch(static_cast<std::size_t>(count));
      std::vector<std::uint8_t> actual_patch(static_cast<std::size_t>(count));
      std::size_t mismatches = 0;
      std::size_t fallbacks = 0;
      std::size_t patch_mismatches = 0;
      // ~4 million rays at 64 per point.
      const std::uint64_t points = 640000 / static_cast<std::uint64_t>(count) + 50;
      for (std::uint64_t point = 0; point < points; ++point) {
        const Frame& f = frames[point % frames.size()];
        const RandomStream stream(11, kHemisphereStream, point);
        const Vec3f origin{1.5f, -2.0f, 3.25f};
        scalar.fill(stream, f.tangent, f.bitangent, f.normal, origin, expected.data(),
                    expected_patch.data());
        fallbacks += static_cast<std::size_t>(fast.fill(
            stream, f.tangent, f.bitangent, f.normal, origin, actual.data(), actual_patch.data()));
        for (std::size_t r = 0; r < expected.size(); ++r) {
          mismatches += same_bits(expected[r], actual[r]) ? 0 : 1;
          // The patch, where it means something (upward rays): the exact one.
          if (expected[r].direction.z > 0.0f) {
            patch_mismatches += expected_patch[r] == actual_patch[r] ? 0 : 1;
            patch_mismatches +=
                expected_patch[r] == tregenza_patch_of(normalize(to_double(expected[r].direction)))
                    ? 0
                    : 1;
          }
        }
      }
      EXPECT_EQ(mismatches, 0u) << fast.kernel_name() << ", " << count << " rays per point";
      EXPECT_EQ(patch_mismatches, 0u) << fast.kernel_name() << ", " << count << " rays per point";
      // The vector path proves all but about one ray in a thousand (near the horizon, or a
      // component within ~3e-12 of a float rounding edge).
      EXPECT_LT(static_cast<double>(fallbacks), 2e-3 * static_cast<double>(points * count))
          << fast.kernel_name() << ", " << count << " rays per point";
      std::printf("%s, %d rays per point: %zu of %zu rays recomputed\n",
                  std::string(fast.kernel_name()).c_str(), count, fallbacks,
                  static_cast<std::size_t>(points * static_cast<std::uint64_t>(count)));
    }
  }
}

TEST(HemisphereBatch, FastestKernelIsOneThisCpuRuns) {
  const HemisphereBatch batch(16);
  EXPECT_TRUE(HemisphereBatch::runs_on_this_cpu(batch.kernel())) << batch.kernel_name();
}

}  // namespace
}  // namespace urbanray::viewfactor
