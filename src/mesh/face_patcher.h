// Cutting one face into patches (grid cells clipped to its outline) and the patches into the
// convex primitives (quads, triangles as quads with v2 == v3) that the ray tracers intersect.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "mesh/face.h"
#include "mesh/patch.h"

namespace urbanray::mesh {

// The patches and primitives of one face, numbered from 0 within it: Patch::id and
// Patch::first_primitive index this face's own arrays, primitives index its own vertices.
struct FacePatches {
  std::vector<Patch> patches;  // row-major: by cell row, then column
  std::vector<Vec3f> vertices;
  std::vector<std::array<std::uint32_t, 4>> primitives;
};

// Relative tolerances of the patcher: pieces smaller than kDropPieceRelativeArea of their
// cell are dropped; a cell whose covered area is within kFullCellRelativeArea of the cell's
// is full and emitted as one quad, the cell rectangle.
inline constexpr double kDropPieceRelativeArea = 1e-12;
inline constexpr double kFullCellRelativeArea = 1e-12;

// The face's grid of make_patch_grid(face.extent_m, patch_size_m), each cell clipped to the
// face outline through the slab decomposition. Deterministic; wide faces are clipped in
// parallel over blocks of columns (TBB).
FacePatches patch_face(const Face& face, double patch_size_m);
// The same into `out`, reusing its arrays' capacity.
void patch_face(const Face& face, double patch_size_m, FacePatches& out);

// An upper bound of the face's patch count: its grid's cell count.
std::size_t max_patch_count(const Face& face, double patch_size_m);

}  // namespace urbanray::mesh
