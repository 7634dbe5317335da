#include "viewfactor/sample_points.h"

#include <algorithm>
#include <array>
#include <cstddef>

#include "core/check.h"
#include "viewfactor/random_stream.h"

namespace urbanray::viewfactor {
namespace {

// A primitive in face coordinates: a convex quad, or a triangle (3 distinct corners).
struct FacePolygon {
  std::array<Vec2, 4> corners;
  int count = 4;
};

std::vector<FacePolygon> patch_polygons(const mesh::Mesh& mesh, const mesh::Patch& patch) {
  const mesh::FaceFrame& frame = mesh.faces[patch.face_id].frame;
  std::vector<FacePolygon> polygons;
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
  return polygons;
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

}  // namespace

SamplePoints make_sample_points(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                int grid_n, std::uint64_t seed) {
  UR_CHECK(grid_n >= 1, "sample grid is at least 1 x 1");
  UR_CHECK(elements.first_element_of_patch.size() == mesh.patches.size() + 1,
           "element table matches the mesh");
  SamplePoints result;
  result.first_point_of_patch.reserve(mesh.patches.size() + 1);
  result.points_per_element.assign(elements.elements.size(), 0);
  const double inv_n = 1.0 / static_cast<double>(grid_n);

  for (const mesh::Patch& patch : mesh.patches) {
    result.first_point_of_patch.push_back(static_cast<std::uint32_t>(result.points.size()));
    const mesh::FaceFrame& frame = mesh.faces[patch.face_id].frame;
    const std::vector<FacePolygon> polygons = patch_polygons(mesh, patch);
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
      result.points.push_back(point);
    };
    const std::size_t before = result.points.size();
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
    if (result.points.size() == before && !polygons.empty()) {
      const FacePolygon& first = polygons.front();
      Vec2 centre{0.0, 0.0};
      for (int c = 0; c < first.count; ++c) {
        centre = centre + first.corners[static_cast<std::size_t>(c)];
      }
      add_point(centre * (1.0 / static_cast<double>(first.count)));
    }
    // Group the patch's points by element (stable: keeps the stratum order within each), so
    // the accumulators see every element's points together.
    std::stable_sort(result.points.begin() + static_cast<std::ptrdiff_t>(before),
                     result.points.end(), [](const SamplePoint& a, const SamplePoint& b) {
                       return a.element_id < b.element_id;
                     });
  }
  result.first_point_of_patch.push_back(static_cast<std::uint32_t>(result.points.size()));
  return result;
}

}  // namespace urbanray::viewfactor
