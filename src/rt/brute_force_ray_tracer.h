// The reference backend: every ray is tested against every primitive, in double precision.
// Slow (O(rays x primitives)) and obviously right; the other backends are tested against it.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "core/vec.h"
#include "mesh/mesh.h"
#include "rt/ray_tracer.h"
#include "rt/traced_geometry.h"

namespace urbanray::rt {

class BruteForceRayTracer final : public RayTracer {
 public:
  // Over the mesh's primitives or its merged ones (rt/traced_geometry.h); the mesh must
  // outlive the tracer.
  explicit BruteForceRayTracer(const mesh::Mesh& mesh, PrimitiveSet set = PrimitiveSet::patches);

  std::string_view backend_name() const override { return "brute_force"; }

  // Closest hit with t in [t_min, t_max]; of hits at exactly the same t, the smallest
  // primitive id wins. Coherence is ignored.
  void intersect(std::span<const Ray> rays, std::span<Hit> hits,
                 Coherence coherence = Coherence::incoherent) const override;
  void occluded(std::span<const Ray> rays, std::span<std::uint8_t> occluded,
                Coherence coherence = Coherence::incoherent) const override;

 private:
  // A triangle of a primitive, as the Moller-Trumbore test wants it: a corner and the two
  // edges leaving it.
  struct Triangle {
    Vec3 corner;
    Vec3 edge1;
    Vec3 edge2;
    std::uint32_t primitive_id = 0;
  };

  Hit closest_hit(const Ray& ray) const;
  bool any_hit(const Ray& ray) const;

  TracedGeometry geometry_;
  std::vector<Triangle> triangles_;  // in primitive order
};

}  // namespace urbanray::rt
