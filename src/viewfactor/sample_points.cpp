#include "viewfactor/sample_points.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>

#include "core/check.h"
#include "viewfactor/large_vector.h"
#include "viewfactor/ordered_chunks.h"
#include "viewfactor/random_stream.h"

namespace urbanray::viewfactor {
namespace {

// A primitive in face coordinates: a convex quad, or a triangle (3 distinct corners).
struct FacePolygon {
  std::array<Vec2, 4> corners;
  int count = 4;
};

// The patch's primitives in face coordinates, into `polygons` (a buffer reused per patch).
void patch_polygons(const mesh::Mesh& mesh, const mesh::Patch& patch,
                    std::vector<FacePolygon>& polygons) {
  const mesh::FaceFrame& frame = mesh.faces[patch.face_id].frame;
  polygons.clear();
  for (std::uint32_t k = 0; k < patch.primitive_count; ++k) {
    const auto& prim = mesh.primitives[patch.first_primitive + k];
    FacePolygon polygon;
    polygon.count = prim[2] == prim[3] ? 3 : 4;
    for (int c = 0; c < polygon.count; ++c) {
      polygon.corners[static_cast<std::size_t>(c)] =
          frame.to_face(to_double(mesh.vertices[prim[static_cast<std::size_t>(c)]]));
    }
    polygons.push_back(polygon);
  }
}

// Convex polygon containment: the point is on the same side of every edge (either winding).
bool contains(const FacePolygon& polygon, Vec2 p) {
  bool has_negative = false;
  bool has_positive = false;
  for (int c = 0; c < polygon.count; ++c) {
    const Vec2 a = polygon.corners[static_cast<std::size_t>(c)];
    const Vec2 b = polygon.corners[static_cast<std::size_t>((c + 1) % polygon.count)];
    const double side = cross(b - a, p - a);
    has_negative = has_negative || side < 0.0;
    has_positive = has_positive || side > 0.0;
  }
  return !(has_negative && has_positive);
}

bool inside_patch(const std::vector<FacePolygon>& polygons, Vec2 p) {
  for (const FacePolygon& polygon : polygons) {
    if (contains(polygon, p)) return true;
  }
  return false;
}

// One chunk's points and per-patch counts, reused by every chunk through its slot.
struct PatchChunkWork {
  std::vector<SamplePoint> points;
  std::vector<std::uint32_t> point_count;  // per patch of the chunk
  std::vector<FacePolygon> polygons;
};

// Patches per chunk: ~40 ns of work each (one point per patch), so chunks of ~40 us and up.
constexpr std::size_t kPatchesPerChunk = 1024;

}  // namespace

SamplePoints make_sample_points(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                int grid_n, std::uint64_t seed) {
  UR_CHECK_GE(grid_n, 1, "sample grid is at least 1 x 1");
  UR_CHECK_EQ(elements.first_element_of_patch.size(), mesh.patches.size() + 1,
              "element table matches the mesh");
  SamplePoints result;
  const std::size_t patch_count = mesh.patches.size();
  const auto strata = static_cast<std::size_t>(grid_n) * static_cast<std::size_t>(grid_n);
  // At most N^2 points per patch, and all but clipped patches get that many: a bound that is
  // nearly exact (pages never written cost no memory).
  reserve_large(result.points, patch_count * strata);
  reserve_large(result.first_point_of_patch, patch_count + 1);
  // Patches own disjoint elements, so chunks count their own elements' points in place.
  resize_large(result.points_per_element, elements.elements.size(), std::uint32_t{0});
  const double inv_n = 1.0 / static_cast<double>(grid_n);

  // Patch p's points, appended to `points`: its own random stream, so any chunking gives
  // the same points.
  const auto sample_patch = [&](const mesh::Patch& patch, PatchChunkWork& work) {
    const mesh::FaceFrame& frame = mesh.faces[patch.face_id].frame;
    patch_polygons(mesh, patch, work.polygons);
    const std::vector<FacePolygon>& polygons = work.polygons;
    std::vector<SamplePoint>& points = work.points;
    const Vec2 lo = patch.cell.min_m;
    const Vec2 size = patch.cell.max_m - patch.cell.min_m;
    RandomStream rng(seed, kSamplePointStream, patch.id);
    const auto add_point = [&](Vec2 uv) {
      SamplePoint point;
      point.face_uv_m = uv;
      point.position_m = frame.to_world(uv);
      point.normal = frame.normal;
      point.patch_id = patch.id;
      point.element_id = elements.element_at(patch.id, uv);
      ++result.points_per_element[point.element_id];
      points.push_back(point);
    };
    const std::size_t before = points.size();
    for (int row = 0; row < grid_n; ++row) {
      for (int column = 0; column < grid_n; ++column) {
        for (int attempt = 0; attempt < kRedrawsPerStratum; ++attempt) {
          // Jittered stratified sampling (Pharr et al., PBRT 3rd ed., 7.3).
          const double su = (static_cast<double>(column) + rng.uniform()) * inv_n;
          const double sv = (static_cast<double>(row) + rng.uniform()) * inv_n;
          const Vec2 uv{lo.x + su * size.x, lo.y + sv * size.y};
          if (inside_patch(polygons, uv)) {
            add_point(uv);
            break;
          }
        }
      }
    }
    if (points.size() == before && !polygons.empty()) {
      const FacePolygon& first = polygons.front();
      Vec2 centre{0.0, 0.0};
      for (int c = 0; c < first.count; ++c) {
        centre = centre + first.corners[static_cast<std::size_t>(c)];
      }
      add_point(centre * (1.0 / static_cast<double>(first.count)));
    }
    // An element of a split patch that no stratified point landed on (a sliver of window
    // frame, say) gets one point inside it, so every element has rays of its own.
    const std::uint32_t first_element = elements.first_element_of_patch[patch.id];
    const std::uint32_t element_count = elements.element_count_of_patch(patch.id);
    if (element_count > 1) {
      for (std::uint32_t e = first_element; e < first_element + element_count; ++e) {
        if (result.points_per_element[e] == 0) add_point(elements.elements[e].inside_uv_m);
      }
    }
    // Group the patch's points by element (stable: keeps the stratum order within each), so
    // the accumulators see every element's points together. Mostly one element: no sort.
    const auto patch_first = points.begin() + static_cast<std::ptrdiff_t>(before);
    const auto by_element = [](const SamplePoint& a, const SamplePoint& b) {
      return a.element_id < b.element_id;
    };
    if (!std::is_sorted(patch_first, points.end(), by_element)) {
      std::stable_sort(patch_first, points.end(), by_element);
    }
    return static_cast<std::uint32_t>(points.size() - before);
  };

  // Chunks of patches in parallel, appended in patch order.
  const std::size_t chunk_count = (patch_count + kPatchesPerChunk - 1) / kPatchesPerChunk;
  std::vector<PatchChunkWork> slots(chunk_slot_count());
  for_each_chunk_in_order(
      chunk_count, slots.size(),
      [&](std::size_t slot, std::size_t chunk) {
        PatchChunkWork& work = slots[slot];
        work.points.clear();
        work.point_count.clear();
        const std::size_t last = std::min(patch_count, (chunk + 1) * kPatchesPerChunk);
        for (std::size_t p = chunk * kPatchesPerChunk; p < last; ++p) {
          work.point_count.push_back(sample_patch(mesh.patches[p], work));
        }
      },
      [&](std::size_t slot, std::size_t /*chunk*/) {
        const PatchChunkWork& work = slots[slot];
        auto offset = static_cast<std::uint32_t>(result.points.size());
        for (const std::uint32_t count : work.point_count) {
          result.first_point_of_patch.push_back(offset);
          offset += count;
        }
        append_large(result.points, std::span<const SamplePoint>(work.points));
      });
  result.first_point_of_patch.push_back(static_cast<std::uint32_t>(result.points.size()));
  return result;
}

}  // namespace urbanray::viewfactor
