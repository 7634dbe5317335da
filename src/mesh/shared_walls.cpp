#include "mesh/shared_walls.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.h"
#include "core/check.h"

namespace urbanray::mesh {
namespace {

struct Box {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()};
  void add(const Vec3& p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  bool overlaps(const Box& o, double margin) const {
    return lo.x <= o.hi.x + margin && o.lo.x <= hi.x + margin && lo.y <= o.hi.y + margin &&
           o.lo.y <= hi.y + margin && lo.z <= o.hi.z + margin && o.lo.z <= hi.z + margin;
  }
};

Box world_box(const Face& face) {
  Box box;
  for (const auto& ring : face.outline.included) {
    for (const Vec2& p : ring) box.add(face.frame.to_world(p));
  }
  return box;
}

// The region of `from`'s face coordinates mapped into `to`'s: through the world, exactly
// affine since both frames are orthonormal and the planes coincide within tolerance.
PlanarRegion mapped(const PlanarRegion& region, const FaceFrame& from, const FaceFrame& to) {
  PlanarRegion out = region;
  for (PolygonWithHoles& polygon : out) {
    for (Vec2& p : polygon.outer) p = to.to_face(from.to_world(p));
    for (auto& hole : polygon.holes) {
      for (Vec2& p : hole) p = to.to_face(from.to_world(p));
    }
  }
  return out;
}

bool is_building_face(const Face& face) {
  return face.building_id.has_value() &&
         (face.kind == SurfaceKind::wall || face.kind == SurfaceKind::roof);
}

}  // namespace

PlanarRegion outline_region(const FaceOutline& outline) {
  PlanarRegion included, excluded;
  for (const auto& ring : outline.included) included.push_back({ring, {}});
  for (const auto& ring : outline.excluded) excluded.push_back({ring, {}});
  // Excluded regions of several rings (even-odd) occur only on the ground, which never
  // shares a wall.
  UR_CHECK(outline.excluded_region.empty(), "building faces have no multi-ring excluded regions");
  return region_difference(region_union(included), region_union(excluded));
}

FaceOutline region_outline(const PlanarRegion& region) {
  FaceOutline outline;
  for (const PolygonWithHoles& polygon : region) {
    outline.included.push_back(polygon.outer);
    for (const auto& hole : polygon.holes) outline.excluded.push_back(hole);
  }
  return outline;
}

SharedWallReport cut_shared_walls(std::vector<Face>& faces) {
  SharedWallReport report;
  const double cos_opposite = std::cos(radians(kSharedNormalTolerance_deg));

  // Step 1: building faces, sorted by the west end of their boxes for a sweep along x.
  std::vector<std::size_t> order;
  std::vector<Box> boxes(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (!is_building_face(faces[i])) continue;
    boxes[i] = world_box(faces[i]);
    order.push_back(i);
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return boxes[a].lo.x < boxes[b].lo.x || (boxes[a].lo.x == boxes[b].lo.x && a < b);
  });

  // Step 2: pairs with overlapping boxes, opposite normals and coincident planes; their
  // overlap, in each face's own coordinates, is hidden on both.
  std::vector<PlanarRegion> regions(faces.size());
  std::vector<PlanarRegion> hidden(faces.size());
  auto region_of = [&](std::size_t i) -> const PlanarRegion& {
    if (regions[i].empty()) regions[i] = outline_region(faces[i].outline);
    return regions[i];
  };
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t a = order[k];
    for (std::size_t m = k + 1; m < order.size(); ++m) {
      const std::size_t b = order[m];
      if (boxes[b].lo.x > boxes[a].hi.x + kSharedPlaneTolerance_m) break;
      if (faces[a].building_id == faces[b].building_id) continue;
      if (!boxes[a].overlaps(boxes[b], kSharedPlaneTolerance_m)) continue;
      const FaceFrame& fa = faces[a].frame;
      const FaceFrame& fb = faces[b].frame;
      if (dot(fa.normal, fb.normal) > -cos_opposite) continue;
      if (std::abs(dot(fb.origin - fa.origin, fa.normal)) > kSharedPlaneTolerance_m) continue;
      PlanarRegion overlap = region_intersection(region_of(a), mapped(region_of(b), fb, fa));
      if (region_area_m2(overlap) < kMinSharedArea_m2) continue;
      ++report.face_pairs;
      PlanarRegion overlap_in_b = mapped(overlap, fa, fb);
      hidden[a].insert(hidden[a].end(), overlap.begin(), overlap.end());
      hidden[b].insert(hidden[b].end(), overlap_in_b.begin(), overlap_in_b.end());
    }
  }

  // Step 3: each touched face keeps what is left of it; faces left with nothing go.
  std::vector<Face> kept;
  kept.reserve(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (hidden[i].empty()) {
      kept.push_back(std::move(faces[i]));
      continue;
    }
    const PlanarRegion exposed = region_difference(region_of(i), region_union(hidden[i]));
    const double exposed_m2 = region_area_m2(exposed);
    report.hidden_area_m2 += faces[i].area_m2 - exposed_m2;
    if (exposed_m2 < kMinSharedArea_m2) {
      ++report.faces_hidden;
      continue;
    }
    ++report.faces_cut;
    faces[i].outline = region_outline(exposed);
    faces[i].area_m2 = exposed_m2;
    kept.push_back(std::move(faces[i]));
  }
  faces = std::move(kept);
  for (std::size_t i = 0; i < faces.size(); ++i) faces[i].id = static_cast<std::uint32_t>(i);
  return report;
}

}  // namespace urbanray::mesh
