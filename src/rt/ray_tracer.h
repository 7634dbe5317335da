// The one interface over every ray-tracing backend (Embree on the CPU, brute force for tests,
// OptiX later). Batches in, results out: implementations are thread-safe for concurrent
// const calls, parallel inside a call, and deterministic (the same rays give the same hits;
// a backend may trace coherent and incoherent batches with different kernels, whose
// distances can differ in the last float bits, so "the same" includes the same Coherence).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "rt/ray.h"

namespace urbanray::rt {

class RayTracer {
 public:
  virtual ~RayTracer() = default;

  virtual std::string_view backend_name() const = 0;

  // hits[i] = the closest hit of rays[i] within [t_min, t_max]. hits.size() == rays.size().
  virtual void intersect(std::span<const Ray> rays, std::span<Hit> hits,
                         Coherence coherence = Coherence::incoherent) const = 0;

  // occluded[i] = 1 when rays[i] hits anything within [t_min, t_max], else 0.
  virtual void occluded(std::span<const Ray> rays, std::span<std::uint8_t> occluded,
                        Coherence coherence = Coherence::incoherent) const = 0;
};

}  // namespace urbanray::rt
