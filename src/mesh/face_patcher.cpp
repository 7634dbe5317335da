#include "mesh/face_patcher.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/check.h"
#include "mesh/patch_grid.h"
#include "mesh/polygon.h"
#include "mesh/slab_decomposition.h"
#include "mesh/trapezoid_clip.h"

namespace urbanray::mesh {
namespace {

constexpr std::uint32_t kNoVertex = UINT32_MAX;

// A non-empty cell, before the face's patches are put in row-major order.
struct ClippedCell {
  std::uint32_t column = 0;
  std::uint32_t row = 0;
  double area_m2 = 0.0;
  Vec2 centroid_uv;
  bool full = false;
  std::uint32_t first_piece = 0;  // into ColumnBlock::pieces; full cells keep none
  std::uint32_t piece_count = 0;
};

// The cells of a block of consecutive columns, column by column, each column by row.
struct ColumnBlock {
  std::vector<ClippedCell> cells;
  std::vector<ConvexPolygon> pieces;
};

// Columns per block: faces narrower than this are clipped by one task, wider ones in
// parallel, block by block.
constexpr std::uint32_t kColumnsPerBlock = 16;

struct Piece {
  std::uint32_t row = 0;
  ConvexPolygon polygon;
  AreaCentroid area;
};

// Working memory of clip_column, kept per thread (its body never waits on other tasks, so a
// thread never re-enters it).
struct ColumnScratch {
  SlabDecomposition::Scratch slabs;
  std::vector<Trapezoid> trapezoids;
  std::vector<Piece> pieces;
};

double cell_area(const PatchGrid& grid, std::uint32_t column, std::uint32_t row) {
  return (grid.u_bounds_m[column + 1] - grid.u_bounds_m[column]) *
         (grid.v_bounds_m[row + 1] - grid.v_bounds_m[row]);
}

// Step 1 of patch_face for one column: trapezoids -> pieces per row band -> cells, appended
// to `block`.
void clip_column(const SlabDecomposition& decomposition, const PatchGrid& grid,
                 std::uint32_t column, double tolerance_m, ColumnScratch& scratch,
                 ColumnBlock& block) {
  scratch.trapezoids.clear();
  decomposition.decompose_column(column, scratch.slabs, scratch.trapezoids);

  auto& pieces = scratch.pieces;
  pieces.clear();
  const double u0 = grid.u_bounds_m[column];
  for (const Trapezoid& trapezoid : scratch.trapezoids) {
    const auto rows = grid.rows_overlapping(std::min(trapezoid.bottom0, trapezoid.bottom1),
                                            std::max(trapezoid.top0, trapezoid.top1));
    for (std::uint32_t row = rows.first; row <= rows.last && rows.first <= rows.last; ++row) {
      const double v_lo = grid.v_bounds_m[row];
      const double v_hi = grid.v_bounds_m[row + 1];
      Piece piece;
      piece.row = row;
      piece.polygon = clip_trapezoid_to_band(trapezoid, v_lo, v_hi, tolerance_m);
      if (piece.polygon.size == 0) continue;
      // Relative to the cell's corner, so that full cells come out at exactly w * h.
      piece.area = area_and_centroid(piece.polygon.view(), {u0, v_lo});
      if (piece.area.area_m2 < kDropPieceRelativeArea * cell_area(grid, column, row)) continue;
      pieces.push_back(piece);
    }
  }
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const Piece& a, const Piece& b) { return a.row < b.row; });

  for (std::size_t begin = 0; begin < pieces.size();) {
    std::size_t end = begin;
    const std::uint32_t row = pieces[begin].row;
    double area_m2 = 0.0;
    Vec2 moment{0.0, 0.0};
    for (; end < pieces.size() && pieces[end].row == row; ++end) {
      area_m2 += pieces[end].area.area_m2;
      moment = moment + pieces[end].area.centroid * pieces[end].area.area_m2;
    }
    ClippedCell cell;
    cell.column = column;
    cell.row = row;
    const double full_area_m2 = cell_area(grid, column, row);
    cell.full = std::abs(area_m2 - full_area_m2) <= kFullCellRelativeArea * full_area_m2;
    if (cell.full) {
      cell.area_m2 = full_area_m2;
      cell.centroid_uv = {0.5 * (grid.u_bounds_m[column] + grid.u_bounds_m[column + 1]),
                          0.5 * (grid.v_bounds_m[row] + grid.v_bounds_m[row + 1])};
    } else {
      cell.area_m2 = area_m2;
      cell.centroid_uv = moment * (1.0 / area_m2);
      cell.first_piece = static_cast<std::uint32_t>(block.pieces.size());
      cell.piece_count = static_cast<std::uint32_t>(end - begin);
      for (std::size_t i = begin; i < end; ++i) block.pieces.push_back(pieces[i].polygon);
    }
    block.cells.push_back(cell);
    begin = end;
  }
}

void clip_block(const SlabDecomposition& decomposition, const PatchGrid& grid,
                std::uint32_t block_index, double tolerance_m, ColumnBlock& block) {
  thread_local ColumnScratch scratch;
  block.cells.clear();
  block.pieces.clear();
  const std::uint32_t first = block_index * kColumnsPerBlock;
  const std::uint32_t last = std::min(grid.columns, first + kColumnsPerBlock);
  for (std::uint32_t c = first; c < last; ++c) {
    clip_column(decomposition, grid, c, tolerance_m, scratch, block);
  }
}

// Vertices of one face: grid corners are shared through a dense table, other vertices
// within their cell (begin_cell() starts a cell). Indices are handed out in order of first
// use, so the vertex order follows the (deterministic) patch order. Vertices that are not
// shared still sit at bit-identical positions where neighbouring pieces meet, as both are
// computed from the same face coordinates.
class FaceVertices {
 public:
  FaceVertices(const Face& face, const PatchGrid& grid, std::vector<Vec3f>& vertices)
      : face_(face),
        grid_(grid),
        vertices_(vertices),
        corner_index_(static_cast<std::size_t>(grid.columns + 1) * (grid.rows + 1), kNoVertex) {}

  std::uint32_t corner(std::uint32_t column, std::uint32_t row) {
    std::uint32_t& index =
        corner_index_[static_cast<std::size_t>(row) * (grid_.columns + 1) + column];
    if (index == kNoVertex) {
      index = add({grid_.u_bounds_m[column], grid_.v_bounds_m[row]});
    }
    return index;
  }

  void begin_cell() { cell_vertices_.clear(); }

  // A vertex of a piece of cell (column, row).
  std::uint32_t at(Vec2 uv, std::uint32_t column, std::uint32_t row) {
    const bool on_u_line = uv.x == grid_.u_bounds_m[column] || uv.x == grid_.u_bounds_m[column + 1];
    const bool on_v_line = uv.y == grid_.v_bounds_m[row] || uv.y == grid_.v_bounds_m[row + 1];
    if (on_u_line && on_v_line) {
      return corner(uv.x == grid_.u_bounds_m[column] ? column : column + 1,
                    uv.y == grid_.v_bounds_m[row] ? row : row + 1);
    }
    for (const auto& [known, index] : cell_vertices_) {
      if (known == uv) return index;
    }
    const std::uint32_t index = add(uv);
    cell_vertices_.emplace_back(uv, index);
    return index;
  }

 private:
  std::uint32_t add(Vec2 uv) {
    UR_CHECK_LT(vertices_.size(), kNoVertex, "a face has fewer than 2^32 - 1 vertices");
    vertices_.push_back(to_float(face_.frame.to_world(uv)));
    return static_cast<std::uint32_t>(vertices_.size() - 1);
  }

  const Face& face_;
  const PatchGrid& grid_;
  std::vector<Vec3f>& vertices_;
  std::vector<std::uint32_t> corner_index_;
  std::vector<std::pair<Vec2, std::uint32_t>> cell_vertices_;
};

// A convex piece as primitives, fanned from its first vertex: 3 vertices -> one triangle
// (a quad with v3 == v2), 4 -> one quad, 5 -> a quad and a triangle, 6 -> two quads.
void emit_piece(const std::array<std::uint32_t, ConvexPolygon::kCapacity>& index,
                std::uint8_t count, std::vector<std::array<std::uint32_t, 4>>& primitives) {
  for (std::uint8_t i = 1; i + 1 < count;) {
    if (i + 2 < count) {
      primitives.push_back({index[0], index[i], index[i + 1], index[i + 2]});
      i = static_cast<std::uint8_t>(i + 2);
    } else {
      primitives.push_back({index[0], index[i], index[i + 1], index[i + 1]});
      i = static_cast<std::uint8_t>(i + 1);
    }
  }
}

}  // namespace

void patch_face(const Face& face, double patch_size_m, FacePatches& out) {
  out.patches.clear();
  out.vertices.clear();
  out.primitives.clear();
  const PatchGrid grid = make_patch_grid(face.extent_m, patch_size_m);
  const SlabDecomposition decomposition(face.outline, grid.u_bounds_m);
  const double cell_size_m = std::max(grid.u_bounds_m[1], grid.v_bounds_m[1]);
  const double tolerance_m = 1e-12 * cell_size_m;

  // Step 1: clip every column, blocks of columns in parallel; each block has its own slot.
  const std::uint32_t block_count = (grid.columns + kColumnsPerBlock - 1) / kColumnsPerBlock;
  std::vector<ColumnBlock> blocks(block_count);
  if (block_count == 1) {
    clip_block(decomposition, grid, 0, tolerance_m, blocks[0]);
  } else {
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, block_count, 1),
                      [&](const tbb::blocked_range<std::uint32_t>& range) {
                        for (std::uint32_t b = range.begin(); b != range.end(); ++b) {
                          clip_block(decomposition, grid, b, tolerance_m, blocks[b]);
                        }
                      });
  }

  // Step 2: put the cells in row-major order (a counting sort by row; within a row the
  // blocks, and the columns inside them, come in order).
  std::vector<std::uint32_t> row_start(static_cast<std::size_t>(grid.rows) + 1, 0);
  for (const auto& block : blocks) {
    for (const auto& cell : block.cells) ++row_start[cell.row + 1];
  }
  for (std::uint32_t r = 0; r < grid.rows; ++r) row_start[r + 1] += row_start[r];
  struct CellRef {
    std::uint32_t block;
    std::uint32_t index;
  };
  std::vector<CellRef> order(row_start.back());
  {
    std::vector<std::uint32_t> fill(row_start.begin(), row_start.end() - 1);
    for (std::uint32_t b = 0; b < block_count; ++b) {
      for (std::uint32_t i = 0; i < blocks[b].cells.size(); ++i) {
        order[fill[blocks[b].cells[i].row]++] = {b, i};
      }
    }
  }

  // Step 3: patches and primitives, in that order.
  out.patches.reserve(order.size());
  out.primitives.reserve(order.size());
  FaceVertices vertices(face, grid, out.vertices);
  for (const CellRef& ref : order) {
    const ClippedCell& cell = blocks[ref.block].cells[ref.index];
    const std::uint32_t c = cell.column;
    const std::uint32_t r = cell.row;
    Patch patch;
    patch.id = static_cast<std::uint32_t>(out.patches.size());
    patch.face_id = face.id;
    patch.kind = face.kind;
    patch.building_id = face.building_id;
    // A land-cover grid gives each patch the class at its centroid, so that the physics sees
    // the land cover with material detail off too (on, elements split patches by class).
    patch.material = face.layout.material_grid() != nullptr
                         ? face.layout.at(cell.centroid_uv).material
                         : face.material;
    patch.cell = {c,
                  r,
                  {grid.u_bounds_m[c], grid.v_bounds_m[r]},
                  {grid.u_bounds_m[c + 1], grid.v_bounds_m[r + 1]}};
    patch.centroid_m = face.frame.to_world(cell.centroid_uv);
    patch.normal = face.frame.normal;
    patch.area_m2 = cell.area_m2;
    patch.first_primitive = static_cast<std::uint32_t>(out.primitives.size());
    if (cell.full) {
      out.primitives.push_back({vertices.corner(c, r), vertices.corner(c + 1, r),
                                vertices.corner(c + 1, r + 1), vertices.corner(c, r + 1)});
    } else {
      vertices.begin_cell();
      for (std::uint32_t p = 0; p < cell.piece_count; ++p) {
        const ConvexPolygon& piece = blocks[ref.block].pieces[cell.first_piece + p];
        std::array<std::uint32_t, ConvexPolygon::kCapacity> index{};
        for (std::uint8_t k = 0; k < piece.size; ++k) {
          index[k] = vertices.at(piece.vertices[k], c, r);
        }
        emit_piece(index, piece.size, out.primitives);
      }
    }
    patch.primitive_count =
        static_cast<std::uint32_t>(out.primitives.size()) - patch.first_primitive;
    out.patches.push_back(patch);
  }
}

std::size_t max_patch_count(const Face& face, double patch_size_m) {
  return static_cast<std::size_t>(patch_cell_count(face.extent_m.x, patch_size_m)) *
         patch_cell_count(face.extent_m.y, patch_size_m);
}

FacePatches patch_face(const Face& face, double patch_size_m) {
  FacePatches out;
  patch_face(face, patch_size_m, out);
  return out;
}

}  // namespace urbanray::mesh
