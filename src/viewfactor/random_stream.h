// Deterministic random numbers for the view-factor sampling: SplitMix64 (Steele, Lea & Flood
// 2014), fully specified here so results are the same with every standard library, and with
// a state of one word, so that the one stream per sample point costs nothing to start
// (std::mt19937_64's 312-word seeding took a fifth of the view-factor time). It passes
// BigCrush (ibid.). The mapping to [0, 1) is the top 53 bits of a draw times 2^-53.
#pragma once

#include <cstdint>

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
      : state_(mix_seed(mix_seed(mix_seed(seed) ^ purpose) ^ index)) {}

  // SplitMix64's next(): advance by the golden-ratio increment, output the finalised state.
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // The state before the next draw: draw k (k = 1, 2, ...) from here is the SplitMix64
  // finaliser of state() + k * 0x9E3779B97F4A7C15, so vector code can draw many at once.
  std::uint64_t state() const { return state_; }

 private:
  std::uint64_t state_;
};

// Stream purposes, so the sample-point and ray streams never coincide.
inline constexpr std::uint64_t kSamplePointStream = 0x5350;  // "SP"
inline constexpr std::uint64_t kHemisphereStream = 0x4852;   // "HR"

}  // namespace urbanray::viewfactor
