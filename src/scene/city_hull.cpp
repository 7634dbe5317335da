#include "scene/city_hull.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/angles.h"
#include "core/planar_region.h"
#include "core/plane_axes.h"
#include "scene/footprint.h"
#include "scene/planar_polygon.h"

namespace urbanray::scene {
namespace {

constexpr std::size_t kIdsNamed = 5;

void note_id(std::vector<std::string>& ids, const std::string& id) {
  if (ids.size() < kIdsNamed && (ids.empty() || ids.back() != id)) ids.push_back(id);
}

// A plane's frame: the axes of core/plane_axes.h and a point of the plane as origin.
struct PlaneFrame {
  Vec3 origin, u, v, n;

  static PlaneFrame through(const Vec3& origin, const Vec3& unit_normal) {
    const PlaneAxes axes = plane_axes(unit_normal);
    return {origin, axes.u, axes.v, unit_normal};
  }
  Vec2 to_plane(const Vec3& p) const {
    const Vec3 d = p - origin;
    return {dot(d, u), dot(d, v)};
  }
  Vec3 to_world(Vec2 q) const { return origin + u * q.x + v * q.y; }
};

std::vector<Vec2> to_plane(const PlaneFrame& frame, const std::vector<Vec3>& ring) {
  std::vector<Vec2> out;
  out.reserve(ring.size());
  for (const Vec3& p : ring) out.push_back(frame.to_plane(p));
  return out;
}
std::vector<Vec3> to_world(const PlaneFrame& frame, const std::vector<Vec2>& ring) {
  std::vector<Vec3> out;
  out.reserve(ring.size());
  for (const Vec2& q : ring) out.push_back(frame.to_world(q));
  return out;
}

HullPolygon hull_polygon(HullSurfaceKind kind, const std::string& material, const PlaneFrame& frame,
                         const PolygonWithHoles& polygon) {
  HullPolygon out;
  out.kind = kind;
  out.source_material = material;
  out.outer_m = to_world(frame, polygon.outer);
  for (const auto& hole : polygon.holes) out.holes_m.push_back(to_world(frame, hole));
  return out;
}

// A valid planar piece, in the frame of its plane, before merging.
struct Piece {
  HullSurfaceKind kind;
  std::string material;
  PlaneFrame frame;
  PolygonWithHoles polygon;  // in frame coordinates
  double area_m2 = 0.0;
};

// Step 1 for one polygon: repeated points out, plane fitted, points onto it (or the polygon
// into triangles), outline made valid.
void add_pieces(const RawPolygon& raw, const std::string& id, CityRepairs& repairs,
                std::vector<Piece>& pieces) {
  std::vector<std::vector<Vec3>> rings;
  for (const auto& ring : raw.rings) {
    std::vector<Vec3> kept = without_repeated_points(ring);
    if (kept.size() >= 3)
      rings.push_back(std::move(kept));
    else if (rings.empty())
      break;  // no outer ring
  }
  const Vec3 newell = rings.empty() ? Vec3{} : newell_normal(rings.front());
  const double twice_area = length(newell);
  if (rings.empty() || !(twice_area > 1e-12) || !std::isfinite(twice_area)) {
    ++repairs.degenerate_polygons;
    note_id(repairs.degenerate_ids, id);
    return;
  }
  const Vec3 normal = newell / twice_area;
  Vec3 centroid{};
  for (const Vec3& p : rings.front()) centroid += p;
  centroid = centroid / static_cast<double>(rings.front().size());
  const PlaneFrame frame = PlaneFrame::through(centroid, normal);
  const HullSurfaceKind kind = raw.kind ? *raw.kind : kind_by_normal(normal);

  double off_plane_m = 0.0;
  for (const auto& ring : rings) {
    for (const Vec3& p : ring)
      off_plane_m = std::max(off_plane_m, std::abs(dot(p - centroid, normal)));
  }
  PolygonWithHoles flat{to_plane(frame, rings.front()), {}};
  for (std::size_t r = 1; r < rings.size(); ++r) flat.holes.push_back(to_plane(frame, rings[r]));

  if (off_plane_m > kPlaneTolerance_m) {
    // Triangles of the projected outline, lifted back to the polygon's own points: each is
    // planar by construction.
    ++repairs.triangulated_polygons;
    note_id(repairs.triangulated_ids, id);
    std::map<std::pair<double, double>, Vec3> lifted;
    for (const auto& ring : rings) {
      for (const Vec3& p : ring) {
        const Vec2 q = frame.to_plane(p);
        lifted.emplace(std::pair{q.x, q.y}, p);
      }
    }
    for (const auto& triangle : triangulated(flat)) {
      std::vector<Vec3> corners;
      for (const Vec2& q : triangle) {
        const auto it = lifted.find({q.x, q.y});
        corners.push_back(it != lifted.end() ? it->second : frame.to_world(q));
      }
      RawPolygon piece{{corners}, kind, raw.material_name};
      add_pieces(piece, id, repairs, pieces);
    }
    return;
  }
  if (off_plane_m > 1e-9) ++repairs.projected_polygons;

  if (is_valid_polygon(flat)) {
    if (signed_area(flat.outer) < 0) {
      // A hole-free ring seen from its Newell normal is counter-clockwise; holes follow.
      std::reverse(flat.outer.begin(), flat.outer.end());
    }
    const double area = region_area_m2({flat});
    pieces.push_back({kind, raw.material_name, frame, std::move(flat), area});
    return;
  }
  const PlanarRegion valid = made_valid(flat);
  if (valid.empty()) {
    ++repairs.degenerate_polygons;
    note_id(repairs.degenerate_ids, id);
    return;
  }
  ++repairs.repaired_polygons;
  note_id(repairs.repaired_ids, id);
  for (const PolygonWithHoles& polygon : valid) {
    pieces.push_back({kind, raw.material_name, frame, polygon, region_area_m2({polygon})});
  }
}

}  // namespace

HullSurfaceKind kind_by_normal(const Vec3& unit_normal) {
  const double cos_80 = std::cos(radians(80.0));
  if (unit_normal.z > cos_80) return HullSurfaceKind::roof;
  if (unit_normal.z < -cos_80) return HullSurfaceKind::floor;
  return HullSurfaceKind::wall;
}

std::vector<HullPolygon> cleaned_hull(const std::vector<RawPolygon>& polygons,
                                      const std::string& id, CityRepairs& repairs) {
  std::vector<Piece> pieces;
  for (const RawPolygon& raw : polygons) add_pieces(raw, id, repairs, pieces);

  // Step 2: coplanar pieces of one kind in clusters (normals within kMergeAngle_deg, planes
  // within kPlaneTolerance_m of the cluster's first piece), each cluster's union in the frame
  // of its largest piece.
  const double cos_merge = std::cos(radians(kMergeAngle_deg));
  std::vector<int> cluster(pieces.size(), -1);
  std::vector<std::vector<std::size_t>> clusters;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (cluster[i] >= 0) continue;
    cluster[i] = static_cast<int>(clusters.size());
    clusters.push_back({i});
    for (std::size_t j = i + 1; j < pieces.size(); ++j) {
      if (cluster[j] >= 0 || pieces[j].kind != pieces[i].kind ||
          pieces[j].material != pieces[i].material)
        continue;
      if (dot(pieces[j].frame.n, pieces[i].frame.n) < cos_merge) continue;
      if (std::abs(dot(pieces[j].frame.origin - pieces[i].frame.origin, pieces[i].frame.n)) >
          kPlaneTolerance_m)
        continue;
      cluster[j] = cluster[i];
      clusters.back().push_back(j);
    }
  }

  std::vector<HullPolygon> hull;
  for (const auto& members : clusters) {
    if (members.size() == 1) {
      const Piece& piece = pieces[members.front()];
      hull.push_back(hull_polygon(piece.kind, piece.material, piece.frame, piece.polygon));
      continue;
    }
    const std::size_t largest = *std::max_element(
        members.begin(), members.end(),
        [&](std::size_t a, std::size_t b) { return pieces[a].area_m2 < pieces[b].area_m2; });
    const PlaneFrame& frame = pieces[largest].frame;
    PlanarRegion in_frame;
    for (const std::size_t m : members) {
      const Piece& piece = pieces[m];
      PolygonWithHoles mapped{to_plane(frame, to_world(piece.frame, piece.polygon.outer)), {}};
      for (const auto& hole : piece.polygon.holes)
        mapped.holes.push_back(to_plane(frame, to_world(piece.frame, hole)));
      in_frame.push_back(std::move(mapped));
    }
    const PlanarRegion merged = region_union(in_frame);
    if (merged.size() < members.size()) repairs.merged_polygons += members.size() - merged.size();
    for (const PolygonWithHoles& polygon : merged) {
      hull.push_back(hull_polygon(pieces[largest].kind, pieces[largest].material, frame, polygon));
    }
  }
  return hull;
}

void add_model_building(CityModel& model, BuildingAttributes attributes, std::string parent_id,
                        std::vector<RawPolygon> polygons, bool closed) {
  CityRepairs& repairs = model.repairs;
  const std::string id = attributes.source_id;
  // Six times the enclosed volume by the divergence theorem (fans of each outer ring):
  // positive when the polygons face outwards.
  if (closed) {
    double volume = 0.0;
    for (const RawPolygon& polygon : polygons) {
      if (polygon.rings.empty()) continue;
      const auto& ring = polygon.rings.front();
      for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
        volume += dot(ring[0], cross(ring[i], ring[i + 1]));
      }
    }
    if (volume < 0) {
      ++repairs.reversed_solids;
      note_id(repairs.reversed_ids, id);
      for (RawPolygon& polygon : polygons) {
        for (auto& ring : polygon.rings) std::reverse(ring.begin(), ring.end());
      }
    }
  }
  ModelBuilding building;
  building.attributes = std::move(attributes);
  building.parent_id = std::move(parent_id);
  building.hull = cleaned_hull(polygons, id, repairs);
  if (building.hull.empty()) {
    ++repairs.skipped_objects;
    note_id(repairs.skipped_ids, id);
    return;
  }
  model.buildings.push_back(std::move(building));
}

}  // namespace urbanray::scene
