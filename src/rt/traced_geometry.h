// What a backend traces for a mesh: the mesh's own primitives (every patch's, the default),
// or the merged primitives (mesh/merged_primitives.h: whole cells merged into rectangles,
// for the renderer), with the HitMapper that turns their hits into patches and face (u, v).
// Both sets report the same patches, so a caller picks the set by speed alone: the merged set
// has a BVH some 50 times smaller, the mesh's own keeps Hit::primitive_id a mesh primitive.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "core/vec.h"
#include "mesh/merged_primitives.h"
#include "mesh/mesh.h"
#include "rt/hit_mapping.h"

namespace urbanray::rt {

enum class PrimitiveSet : std::uint8_t { patches, merged };

class TracedGeometry {
 public:
  // The mesh must outlive this; the merged primitives are built here and owned.
  TracedGeometry(const mesh::Mesh& mesh, PrimitiveSet set);

  PrimitiveSet set() const { return set_; }
  std::span<const Vec3f> vertices() const { return vertices_; }
  // Hit::primitive_id indexes these.
  std::span<const std::array<std::uint32_t, 4>> primitives() const { return primitives_; }
  const HitMapper& mapper() const { return mapper_; }

 private:
  PrimitiveSet set_;
  std::optional<mesh::MergedPrimitives> merged_;
  std::span<const Vec3f> vertices_;
  std::span<const std::array<std::uint32_t, 4>> primitives_;
  HitMapper mapper_;
};

}  // namespace urbanray::rt
