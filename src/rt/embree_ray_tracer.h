// The Embree 3 backend (the default on the CPU): one quad geometry over the mesh, traced in
// packets of 16 rays, blocks of packets in parallel with TBB. See
// docs/ray-tracing.md for why quads, packets of 16 and MEDIUM quality.
//
// Without RTC_SCENE_FLAG_ROBUST (20-30% slower on these scenes), Embree's float
// Moller-Trumbore quad test is not watertight: a ray through a vertex or edge shared by
// neighbouring quads can miss all of them (a few percent of rays aimed exactly there; rays
// from random sample points almost never). tests/rt bounds that leak.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <type_traits>

#include "mesh/mesh.h"
#include "rt/embree_device.h"
#include "rt/ray_tracer.h"
#include "rt/traced_geometry.h"

namespace urbanray::rt {

class EmbreeRayTracer final : public RayTracer {
 public:
  // Builds the BVH over the mesh's primitives or its merged ones (rt/traced_geometry.h); the
  // mesh must outlive the tracer (Embree reads the index buffer in place). Embree errors
  // throw std::runtime_error.
  explicit EmbreeRayTracer(const mesh::Mesh& mesh, PrimitiveSet set = PrimitiveSet::patches);

  std::string_view backend_name() const override { return "embree"; }

  void intersect(std::span<const Ray> rays, std::span<Hit> hits,
                 Coherence coherence = Coherence::incoherent) const override;
  void occluded(std::span<const Ray> rays, std::span<std::uint8_t> occluded,
                Coherence coherence = Coherence::incoherent) const override;

 private:
  struct SceneRelease {
    void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
  };

  EmbreeDevice device_;
  std::unique_ptr<std::remove_pointer_t<RTCScene>, SceneRelease> scene_;
  TracedGeometry geometry_;
  const HitMapper& mapper_;  // geometry_'s
};

}  // namespace urbanray::rt
