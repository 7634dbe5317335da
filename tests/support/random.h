// Deterministic random numbers for tests and benchmarks: std::mt19937_64 is specified bit for
// bit by the standard, but std::uniform_real_distribution is not (its output differs between
// standard libraries), so the mapping to [0, 1) is our own.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>

namespace urbanray::support {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1): the top 53 bits of the next output, scaled by 2^-53.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // Uniform integer in [0, count), count > 0.
  std::size_t index(std::size_t count) {
    const auto i = static_cast<std::size_t>(uniform() * static_cast<double>(count));
    return std::min(i, count - 1);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace urbanray::support
