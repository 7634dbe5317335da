#include "mesh/mesh.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/check.h"
#include "mesh/face_builder.h"
#include "mesh/face_patcher.h"
#include "mesh/patch_grid.h"
#include "mesh/shared_walls.h"

namespace urbanray::mesh {
namespace {

// Faces are patched in parallel a chunk at a time and the chunk is appended in face order:
// the output does not depend on the schedule, and only one chunk's copy is held besides the
// mesh. A chunk ends after kChunkCells grid cells (or kChunkFaces faces).
constexpr std::size_t kChunkCells = std::size_t{1} << 18;
constexpr std::size_t kChunkFaces = 1024;

void append_face(const FacePatches& local, Mesh& mesh) {
  const std::size_t vertex_offset = mesh.vertices.size();
  const std::size_t primitive_offset = mesh.primitives.size();
  const std::size_t patch_offset = mesh.patches.size();
  UR_CHECK(vertex_offset + local.vertices.size() < UINT32_MAX &&
               primitive_offset + local.primitives.size() < UINT32_MAX &&
               patch_offset + local.patches.size() < UINT32_MAX,
           "a mesh has fewer than 2^32 - 1 patches, vertices and primitives");
  mesh.vertices.insert(mesh.vertices.end(), local.vertices.begin(), local.vertices.end());
  for (auto quad : local.primitives) {
    for (auto& index : quad) index += static_cast<std::uint32_t>(vertex_offset);
    mesh.primitives.push_back(quad);
  }
  for (Patch patch : local.patches) {
    patch.id = static_cast<std::uint32_t>(mesh.patches.size());
    patch.first_primitive += static_cast<std::uint32_t>(primitive_offset);
    mesh.primitive_patch.insert(mesh.primitive_patch.end(), patch.primitive_count, patch.id);
    mesh.patches.push_back(patch);
  }
}

}  // namespace

std::size_t Mesh::triangle_count() const {
  std::size_t count = 0;
  for (const auto& q : primitives) count += q[2] == q[3] ? 1 : 2;
  return count;
}

Mesh build_mesh(const scene::Scene& scene) {
  const double patch_size_m = scene.settings.patch_size_m;
  UR_CHECK(patch_size_m > 0.0 && std::isfinite(patch_size_m), "the patch size is positive");

  Mesh mesh;
  mesh.faces = build_faces(scene);
  mesh.shared_walls = cut_shared_walls(mesh.faces);
  const std::size_t face_count = mesh.faces.size();

  // Room for the grid cells of every face: an upper bound of the patch count, and about the
  // primitive and vertex counts (most patches are one quad on shared grid corners). Reserved
  // pages that are never written cost nothing.
  std::size_t max_patches = 0;
  std::size_t grid_vertices = 0;
  for (const Face& face : mesh.faces) {
    max_patches += max_patch_count(face, patch_size_m);
    grid_vertices += (patch_cell_count(face.extent_m.x, patch_size_m) + std::size_t{1}) *
                     (patch_cell_count(face.extent_m.y, patch_size_m) + std::size_t{1});
  }
  mesh.patches.reserve(max_patches);
  mesh.vertices.reserve(grid_vertices + grid_vertices / 8);
  mesh.primitives.reserve(max_patches + max_patches / 8);
  mesh.primitive_patch.reserve(max_patches + max_patches / 8);

  std::vector<FacePatches> chunk;
  for (std::size_t begin = 0; begin < face_count;) {
    std::size_t end = begin;
    for (std::size_t cells = 0;
         end < face_count && end - begin < kChunkFaces && (cells < kChunkCells || end == begin);
         ++end) {
      cells += max_patch_count(mesh.faces[end], patch_size_m);
    }
    if (chunk.size() < end - begin) chunk.resize(end - begin);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t f = range.begin(); f != range.end(); ++f) {
                          patch_face(mesh.faces[f], patch_size_m, chunk[f - begin]);
                        }
                      });
    for (std::size_t f = begin; f < end; ++f) append_face(chunk[f - begin], mesh);
    begin = end;
  }
  return mesh;
}

}  // namespace urbanray::mesh
