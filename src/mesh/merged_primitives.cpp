#include "mesh/merged_primitives.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "mesh/face_patcher.h"

namespace urbanray::mesh {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// A patch is a whole cell when the patcher emitted it as the cell rectangle: one quad and
// the cell's area (face_patcher.h's rule, the same tolerance).
bool is_whole_cell(const Patch& patch) {
  const Vec2 size = patch.cell.max_m - patch.cell.min_m;
  const double cell_area_m2 = size.x * size.y;
  return patch.primitive_count == 1 &&
         std::abs(patch.area_m2 - cell_area_m2) <= kFullCellRelativeArea * cell_area_m2;
}

// Adds the mesh's vertex to the merged set once, returning its merged index.
class VertexCompactor {
 public:
  VertexCompactor(const Mesh& mesh, MergedPrimitives& merged)
      : mesh_(mesh), merged_(merged), index_(mesh.vertices.size(), kNone) {}

  std::uint32_t operator()(std::uint32_t mesh_vertex) {
    std::uint32_t& index = index_[mesh_vertex];
    if (index == kNone) {
      index = static_cast<std::uint32_t>(merged_.vertices.size());
      merged_.vertices.push_back(mesh_.vertices[mesh_vertex]);
    }
    return index;
  }

 private:
  const Mesh& mesh_;
  MergedPrimitives& merged_;
  std::vector<std::uint32_t> index_;  // mesh vertex -> merged vertex, kNone until used
};

// The patches of faces [0, faces) are contiguous and in face order (build_mesh): the start of
// each face's range, and the end.
std::vector<std::uint32_t> face_patch_starts(const Mesh& mesh) {
  std::vector<std::uint32_t> starts(mesh.faces.size() + 1, 0);
  for (const Patch& patch : mesh.patches) {
    UR_CHECK_LT(patch.face_id, mesh.faces.size(), "patch faces exist");
    ++starts[patch.face_id + 1];
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) starts[f + 1] += starts[f];
  return starts;
}

void merge_face(const Mesh& mesh, std::uint32_t face_id, std::uint32_t first_patch,
                std::uint32_t end_patch, VertexCompactor& vertex, MergedPrimitives& merged) {
  if (first_patch == end_patch) return;
  std::uint32_t columns = 0;
  std::uint32_t rows = 0;
  for (std::uint32_t p = first_patch; p < end_patch; ++p) {
    columns = std::max(columns, mesh.patches[p].cell.column + 1);
    rows = std::max(rows, mesh.patches[p].cell.row + 1);
  }
  // The face's grid: each cell's whole patch, or kNone (clipped, or no patch).
  const auto at = [columns](std::uint32_t column, std::uint32_t row) {
    return static_cast<std::size_t>(row) * columns + column;
  };
  std::vector<std::uint32_t> whole(static_cast<std::size_t>(columns) * rows, kNone);
  for (std::uint32_t p = first_patch; p < end_patch; ++p) {
    const Patch& patch = mesh.patches[p];
    UR_CHECK_EQ(patch.face_id, face_id, "a face's patches are contiguous");
    if (is_whole_cell(patch)) whole[at(patch.cell.column, patch.cell.row)] = p;
  }

  // Whole and not yet merged.
  const auto free = [&](std::uint32_t column, std::uint32_t row) {
    return whole[at(column, row)] != kNone;
  };
  for (std::uint32_t row = 0; row < rows; ++row) {
    for (std::uint32_t column = 0; column < columns; ++column) {
      if (!free(column, row)) continue;
      std::uint32_t end_column = column + 1;
      while (end_column < columns && free(end_column, row)) ++end_column;
      std::uint32_t end_row = row + 1;
      const auto row_free = [&](std::uint32_t r) {
        for (std::uint32_t c = column; c < end_column; ++c) {
          if (!free(c, r)) return false;
        }
        return true;
      };
      while (end_row < rows && row_free(end_row)) ++end_row;

      CellRectangle rectangle;
      rectangle.face_id = face_id;
      rectangle.columns = end_column - column;
      rectangle.rows = end_row - row;
      rectangle.first_row = static_cast<std::uint32_t>(merged.first_patch_of_row.size());
      const Patch& first = mesh.patches[whole[at(column, row)]];
      rectangle.min_m = first.cell.min_m;
      rectangle.cell_size_m = first.cell.max_m - first.cell.min_m;
      for (std::uint32_t r = row; r < end_row; ++r) {
        const std::uint32_t row_start = whole[at(column, r)];
        // The rectangle's cells in a row are consecutive patches (patch_at relies on it).
        for (std::uint32_t c = column; c < end_column; ++c) {
          UR_CHECK_EQ(whole[at(c, r)], row_start + (c - column),
                      "a row's whole cells are consecutive patches");
          whole[at(c, r)] = kNone;
        }
        merged.first_patch_of_row.push_back(row_start);
      }
      // The corners are the mesh's own: vertex k of the corner cells' quads (counter-clockwise
      // from the lower-left corner, mesh.h).
      const auto corner = [&](std::uint32_t c, std::uint32_t r, int k) {
        const std::uint32_t patch =
            merged.first_patch_of_row[rectangle.first_row + (r - row)] + (c - column);
        return vertex(
            mesh.primitives[mesh.patches[patch].first_primitive][static_cast<std::size_t>(k)]);
      };
      merged.primitives.push_back({corner(column, row, 0), corner(end_column - 1, row, 1),
                                   corner(end_column - 1, end_row - 1, 2),
                                   corner(column, end_row - 1, 3)});
      UR_CHECK_LT(merged.rectangles.size(), MergedPrimitives::kRectangleTarget,
                  "fewer than 2^31 rectangles");
      merged.primitive_target.push_back(MergedPrimitives::kRectangleTarget +
                                        static_cast<std::uint32_t>(merged.rectangles.size()));
      merged.primitive_face.push_back(face_id);
      merged.rectangles.push_back(rectangle);
    }
  }

  // The clipped cells' primitives, as they are.
  for (std::uint32_t p = first_patch; p < end_patch; ++p) {
    const Patch& patch = mesh.patches[p];
    if (is_whole_cell(patch)) continue;
    for (std::uint32_t k = 0; k < patch.primitive_count; ++k) {
      const auto& quad = mesh.primitives[patch.first_primitive + k];
      merged.primitives.push_back(
          {vertex(quad[0]), vertex(quad[1]), vertex(quad[2]), vertex(quad[3])});
      merged.primitive_target.push_back(p);
      merged.primitive_face.push_back(face_id);
    }
  }
}

}  // namespace

MergedPrimitives merge_primitives(const Mesh& mesh) {
  UR_CHECK_LT(mesh.patches.size(), MergedPrimitives::kRectangleTarget, "fewer than 2^31 patches");
  MergedPrimitives merged;
  VertexCompactor vertex(mesh, merged);
  const std::vector<std::uint32_t> starts = face_patch_starts(mesh);
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f) {
    merge_face(mesh, f, starts[f], starts[f + 1], vertex, merged);
  }
  return merged;
}

}  // namespace urbanray::mesh
