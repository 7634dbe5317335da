// Patches: the cells of a face's (u, v) grid, clipped to its outline. The unit the thesis
// calls a patch; all per-surface results are reported per patch (or per element of a patch).
#pragma once

#include <cstdint>
#include <optional>

#include "core/vec.h"
#include "materials/material_catalog.h"
#include "mesh/face.h"

namespace urbanray::mesh {

// A cell of a face's patch grid, in face coordinates.
struct PatchCell {
  std::uint32_t column = 0;  // along u
  std::uint32_t row = 0;     // along v
  Vec2 min_m;                // (u0, v0)
  Vec2 max_m;                // (u1, v1)
};

struct Patch {
  std::uint32_t id = 0;  // index into Mesh::patches
  std::uint32_t face_id = 0;
  SurfaceKind kind = SurfaceKind::wall;
  std::optional<int> building_id;
  // The face's material; on a face with a land-cover grid, the grid's at the patch's centroid.
  materials::MaterialId material;
  PatchCell cell;
  Vec3 centroid_m;  // area-weighted centroid of the clipped cell
  Vec3 normal;      // the face's normal
  double area_m2 = 0.0;
  // The patch's primitives are Mesh::primitives[first_primitive, first_primitive + count).
  std::uint32_t first_primitive = 0;
  std::uint32_t primitive_count = 0;
};

}  // namespace urbanray::mesh
