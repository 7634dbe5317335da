// The mesh's surfaces in far fewer primitives, for rays that need the patch they hit but not
// the mesh's own primitive (the renderer's camera and shadow rays): on every face, rectangles
// of whole patch cells (cells the outline covers entirely, each one quad in the mesh) are
// merged into one quad per rectangle; the primitives of clipped cells are kept as they are.
// The surfaces are the same (a merged quad's corners are the mesh's own corner vertices), so
// a ray hits the same point; a hit on a merged quad finds its patch from the hit's face
// (u, v) through the rectangle's cells (patch_at). A wall of 40 patches becomes one quad; the
// 1,000-building city of the render benchmark, 631,933 primitives, becomes 46,471.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "mesh/mesh.h"

namespace urbanray::mesh {

// A rectangle of whole cells of one face's patch grid: columns x rows cells from the cell
// whose lower corner (min u, min v) is min_m, each cell_size_m. The patch of the cell in
// column c and row r of the rectangle (both from 0) is first_patch_of_row[first_row + r] + c:
// a face's patches are numbered row by row (mesh.h), and a rectangle's cells in a row are
// consecutive patches.
struct CellRectangle {
  std::uint32_t face_id = 0;
  std::uint32_t columns = 0;
  std::uint32_t rows = 0;
  std::uint32_t first_row = 0;  // into MergedPrimitives::first_patch_of_row
  Vec2 min_m;
  Vec2 cell_size_m;
};

struct MergedPrimitives {
  // A target's value that is not a patch id: the primitive is rectangle
  // (target - kRectangleTarget) of `rectangles`.
  static constexpr std::uint32_t kRectangleTarget = std::uint32_t{1} << 31;

  std::vector<Vec3f> vertices;                           // world coordinates
  std::vector<std::array<std::uint32_t, 4>> primitives;  // as Mesh::primitives
  // Per primitive: the patch of a kept primitive, or kRectangleTarget + its rectangle's index.
  std::vector<std::uint32_t> primitive_target;
  std::vector<std::uint32_t> primitive_face;  // per primitive
  std::vector<CellRectangle> rectangles;
  std::vector<std::uint32_t> first_patch_of_row;  // per rectangle row

  // The patch of rectangle `rectangle` at face point face_uv_m: the cell holding it, the
  // nearest cell of the rectangle where rounding puts the point just outside.
  std::uint32_t patch_at(std::uint32_t rectangle, Vec2 face_uv_m) const {
    const CellRectangle& r = rectangles[rectangle];
    const std::uint32_t column = cell_index((face_uv_m.x - r.min_m.x) / r.cell_size_m.x, r.columns);
    const std::uint32_t row = cell_index((face_uv_m.y - r.min_m.y) / r.cell_size_m.y, r.rows);
    return first_patch_of_row[r.first_row + row] + column;
  }

 private:
  // floor(x) clamped to [0, count - 1]; NaN gives 0.
  static std::uint32_t cell_index(double x, std::uint32_t count) {
    if (!(x >= 1.0)) return 0;
    const double last = static_cast<double>(count - 1);
    return x >= last ? count - 1 : static_cast<std::uint32_t>(x);
  }
};

// Merges every face's whole cells into rectangles, greedily: in row order, each whole cell
// not yet merged starts a rectangle that grows along u as far as the cells stay whole and
// unmerged, then along v as far as all its columns do. Primitives are listed face by face,
// each face's rectangles first, then its clipped cells' primitives in mesh order.
MergedPrimitives merge_primitives(const Mesh& mesh);

}  // namespace urbanray::mesh
