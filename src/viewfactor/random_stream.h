// Deterministic random numbers for the view-factor sampling: one SplitMix64 stream
// (core/split_mix64.h) per (seed, purpose, index), e.g. one per sample point, so results do
// not depend on how the work is split between threads. A state of one word, so that a stream
// costs nothing to start (std::mt19937_64's 312-word seeding took a fifth of the view-factor
// time).
#pragma once

#include <cstdint>

#include "core/split_mix64.h"

namespace urbanray::viewfactor {

class RandomStream {
 public:
  // The seeds of neighbouring streams are decorrelated by SplitMix64's mix at each level.
  RandomStream(std::uint64_t seed, std::uint64_t purpose, std::uint64_t index)
      : generator_(split_mix64_mix(split_mix64_mix(split_mix64_mix(seed) ^ purpose) ^ index)) {}

  std::uint64_t next() { return generator_.next(); }
  double uniform() { return generator_.uniform(); }

  // The state before the next draw (SplitMix64::state): vector code draws many at once.
  std::uint64_t state() const { return generator_.state(); }

 private:
  SplitMix64 generator_;
};

// Stream purposes, so the sample-point and ray streams never coincide.
inline constexpr std::uint64_t kSamplePointStream = 0x5350;  // "SP"
inline constexpr std::uint64_t kHemisphereStream = 0x4852;   // "HR"

}  // namespace urbanray::viewfactor
