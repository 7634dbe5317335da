// The one seeded random-number generator of urbanray: SplitMix64 (Steele, Lea & Flood, "Fast
// splittable pseudorandom number generators", OOPSLA 2014; Vigna's splitmix64.c), written out
// here so that one seed gives the same numbers on every machine and with every standard
// library (std::mt19937_64 is specified, but std::uniform_*_distribution's output is not and
// differs between libraries). Its state is one word, so one stream per sample point, pixel
// or sensor costs nothing to start, and it passes BigCrush (ibid.).
//
//   split_mix64_mix(x)        the output function (a bijective 64-bit mix with good
//                             avalanche): decorrelates the seeds of neighbouring streams
//   SplitMix64(seed)          a stream: next() advances the state by kSplitMix64Increment
//                             and returns the mix of the new state
//   unit_interval(bits)       the top 53 bits of a draw times 2^-53: a double in [0, 1)
#pragma once

#include <cstdint>

namespace urbanray {

// The golden-ratio increment 2^64 / phi, odd, by which the state advances per draw.
inline constexpr std::uint64_t kSplitMix64Increment = 0x9E3779B97F4A7C15ull;

// SplitMix64's finaliser applied to x + kSplitMix64Increment: the first draw of a stream
// seeded with x.
constexpr std::uint64_t split_mix64_mix(std::uint64_t x) {
  x += kSplitMix64Increment;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The top 53 bits of `bits` as a double in [0, 1), every value a multiple of 2^-53.
constexpr double unit_interval(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}

  // SplitMix64's next(): advance by the increment, output the finalised state.
  constexpr std::uint64_t next() {
    const std::uint64_t draw = split_mix64_mix(state_);
    state_ += kSplitMix64Increment;
    return draw;
  }
  // Uniform in [0, 1): unit_interval(next()).
  constexpr double uniform() { return unit_interval(next()); }

  // Uniform in [0, n), n > 0, without modulo bias: draws below 2^64 mod n are rejected, so the
  // accepted range is a whole number of copies of [0, n) (the classic rejection method; e.g.
  // Lemire, "Fast random integer generation in an interval", ACM TOMACS 2019, section 2).
  constexpr std::uint64_t below(std::uint64_t n) {
    const std::uint64_t rejected = (0 - n) % n;  // 2^64 mod n
    while (true) {
      const std::uint64_t draw = next();
      if (draw >= rejected) return draw % n;
    }
  }

  // The state before the next draw: draw k (k = 1, 2, ...) from here is
  // split_mix64_mix(state() + (k - 1) * kSplitMix64Increment), so vector code can draw many
  // at once.
  constexpr std::uint64_t state() const { return state_; }

 private:
  std::uint64_t state_;
};

}  // namespace urbanray
