#include "rt/traced_geometry.h"

namespace urbanray::rt {
namespace {

HitMapper make_mapper(const mesh::Mesh& mesh, const std::optional<mesh::MergedPrimitives>& merged) {
  return merged ? HitMapper(mesh, *merged) : HitMapper(mesh);
}

}  // namespace

TracedGeometry::TracedGeometry(const mesh::Mesh& mesh, PrimitiveSet set)
    : set_(set),
      merged_(set == PrimitiveSet::merged ? std::optional(mesh::merge_primitives(mesh))
                                          : std::nullopt),
      vertices_(merged_ ? std::span<const Vec3f>(merged_->vertices)
                        : std::span<const Vec3f>(mesh.vertices)),
      primitives_(merged_ ? std::span<const std::array<std::uint32_t, 4>>(merged_->primitives)
                          : std::span<const std::array<std::uint32_t, 4>>(mesh.primitives)),
      mapper_(make_mapper(mesh, merged_)) {}

}  // namespace urbanray::rt
