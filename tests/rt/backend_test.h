// The fixture of the suites that run against every built backend: the parameter is the
// backend's name, from built_backends().
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rt/ray_tracer.h"
#include "rt/ray_tracer_factory.h"

namespace urbanray::rt::testing {

class BackendTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<RayTracer> make_tracer(const mesh::Mesh& mesh) const {
    return make_ray_tracer(GetParam(), mesh);
  }
};

inline std::vector<Hit> intersect_all(const RayTracer& tracer, std::span<const Ray> rays,
                                      Coherence coherence = Coherence::incoherent) {
  std::vector<Hit> hits(rays.size());
  tracer.intersect(rays, hits, coherence);
  return hits;
}

inline std::vector<std::uint8_t> occluded_all(const RayTracer& tracer, std::span<const Ray> rays,
                                              Coherence coherence = Coherence::incoherent) {
  std::vector<std::uint8_t> occluded(rays.size(), 2);
  tracer.occluded(rays, occluded, coherence);
  return occluded;
}

inline Hit intersect_one(const RayTracer& tracer, const Ray& ray) {
  return intersect_all(tracer, std::span<const Ray>(&ray, 1)).front();
}

inline bool occluded_one(const RayTracer& tracer, const Ray& ray) {
  return occluded_all(tracer, std::span<const Ray>(&ray, 1)).front() == 1;
}

// Test names read "AllBackends/AnalyticTest.HitsQuad/embree".
inline std::string backend_name(const ::testing::TestParamInfo<std::string>& info) {
  return info.param;
}

}  // namespace urbanray::rt::testing
