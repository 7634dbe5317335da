// Deterministic random numbers for the view-factor sampling. std::mt19937_64 is specified
// bit-exactly by the standard, but std::uniform_real_distribution is not (its output differs
// between standard libraries), so the mapping to [0, 1) is our own: the top 53 bits of a draw
// times 2^-53 (every double in [0, 1) on that grid equally likely).
#pragma once

#include <cstdint>
#include <random>

namespace urbanray::viewfactor {

// SplitMix64 finaliser (Steele, Lea & Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014): decorrelates the seeds of neighbouring streams.
constexpr std::uint64_t mix_seed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// One independent stream per (seed, purpose, index): e.g. one per sample point, so results do
// not depend on how the work is split between threads.
class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t purpose, std::uint64_t index)
      : engine_(mix_seed(mix_seed(mix_seed(seed) ^ purpose) ^ index)) {}

  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

// Stream purposes, so the sample-point and ray streams never coincide.
inline constexpr std::uint64_t kSamplePointStream = 0x5350;  // "SP"
inline constexpr std::uint64_t kHemisphereStream = 0x4852;  // "HR"

}  // namespace urbanray::viewfactor
