#include "mesh/terrain_pieces.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>

#include "mesh/polygon.h"

namespace urbanray::mesh {
namespace {

struct Box {
  Vec2 lower{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 upper{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  void add(Vec2 p) {
    lower = {std::min(lower.x, p.x), std::min(lower.y, p.y)};
    upper = {std::max(upper.x, p.x), std::max(upper.y, p.y)};
  }
  bool overlaps(const Box& other) const {
    return lower.x < other.upper.x && other.lower.x < upper.x && lower.y < other.upper.y &&
           other.lower.y < upper.y;
  }
  bool inside(const Box& other) const {
    return lower.x >= other.lower.x && upper.x <= other.upper.x && lower.y >= other.lower.y &&
           upper.y <= other.upper.y;
  }
};

// The plane through `point` with upward unit normal `normal`: its height above (x, y).
struct HeightPlane {
  Vec3 point;
  Vec3 normal;
  double distance(const Vec3& p) const { return std::abs(dot(p - point, normal)); }
  double height_at(Vec2 p) const {
    return point.z - (normal.x * (p.x - point.x) + normal.y * (p.y - point.y)) / normal.z;
  }
};

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// For each triangle and edge k (vertex k to k + 1), the triangle across it, or kNone.
std::vector<std::array<std::uint32_t, 3>> neighbours_of(const scene::Terrain& terrain) {
  const auto& triangles = terrain.triangles();
  std::vector<std::array<std::uint32_t, 3>> across(triangles.size(), {kNone, kNone, kNone});
  std::unordered_map<std::uint64_t, std::uint64_t> first_side;  // edge -> triangle * 3 + k
  first_side.reserve(triangles.size() * 2);
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint64_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      const std::uint64_t key = std::min(a, b) << 32 | std::max(a, b);
      const auto [it, inserted] = first_side.emplace(key, std::uint64_t{t} * 3 + k);
      if (inserted) continue;
      const auto other = static_cast<std::uint32_t>(it->second / 3);
      across[t][k] = other;
      across[other][it->second % 3] = t;
    }
  }
  return across;
}

// The outline, seen from above, of a piece made of neighbouring triangles: the edges that no
// other triangle of the piece shares, chained into rings - exact, since neighbours share
// their vertices, and far cheaper than a polygon union. Counter-clockwise triangles give a
// counter-clockwise outer ring and clockwise holes. None when the outline touches itself at a
// vertex (two outline edges leave it) or has more than one outer ring; the caller then merges
// the triangles with GEOS.
std::optional<PolygonWithHoles> outline_of(const scene::Terrain& terrain,
                                           const std::vector<std::uint32_t>& group,
                                           const std::vector<std::uint32_t>& piece_of,
                                           const std::vector<std::array<std::uint32_t, 3>>& across,
                                           std::uint32_t piece) {
  const auto& triangles = terrain.triangles();
  const auto& vertices = terrain.vertices_m();
  std::unordered_map<std::uint32_t, std::uint32_t> next;  // outline edge a -> b, by a
  for (const std::uint32_t t : group) {
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t other = across[t][k];
      if (other != kNone && piece_of[other] == piece) continue;
      if (!next.emplace(triangles[t][k], triangles[t][(k + 1) % 3]).second) return std::nullopt;
    }
  }
  PolygonWithHoles polygon;
  bool has_outer = false;
  while (!next.empty()) {
    const std::uint32_t start = next.begin()->first;
    std::vector<Vec2> ring;
    std::uint32_t at = start;
    do {
      const auto it = next.find(at);
      if (it == next.end()) return std::nullopt;  // not closed: leave it to GEOS
      ring.push_back({vertices[at].x, vertices[at].y});
      at = it->second;
      next.erase(it);
    } while (at != start);
    if (signed_area(ring) > 0.0) {
      if (has_outer) return std::nullopt;
      polygon.outer = std::move(ring);
      has_outer = true;
    } else {
      polygon.holes.push_back(std::move(ring));
    }
  }
  if (!has_outer) return std::nullopt;
  return polygon;
}

std::vector<Vec3> lifted(const std::vector<Vec2>& ring, const HeightPlane& plane) {
  std::vector<Vec3> points;
  points.reserve(ring.size());
  for (const Vec2& p : ring) points.push_back({p.x, p.y, plane.height_at(p)});
  return points;
}

}  // namespace

std::vector<TerrainPiece> terrain_pieces(const scene::Terrain& terrain, Vec2 lower_m, Vec2 upper_m,
                                         const PlanarRegion& footprints) {
  const auto& vertices = terrain.vertices_m();
  const auto& triangles = terrain.triangles();
  const auto across = neighbours_of(terrain);
  const Box ground{lower_m, upper_m};
  const PlanarRegion rectangle{{{{lower_m.x, lower_m.y},
                                 {upper_m.x, lower_m.y},
                                 {upper_m.x, upper_m.y},
                                 {lower_m.x, upper_m.y}},
                                {}}};
  std::vector<Box> footprint_boxes;
  footprint_boxes.reserve(footprints.size());
  for (const PolygonWithHoles& footprint : footprints) {
    Box box;
    for (const Vec2& p : footprint.outer) box.add(p);
    footprint_boxes.push_back(box);
  }

  std::vector<TerrainPiece> pieces;
  std::vector<std::uint8_t> taken(triangles.size(), 0);
  std::vector<std::uint32_t> piece_of(triangles.size(), kNone);
  std::vector<std::uint32_t> group, queue;
  for (std::uint32_t seed = 0; seed < triangles.size(); ++seed) {
    if (taken[seed]) continue;
    // Step 1: grow a piece from the seed over neighbours within the tolerance of its plane.
    const Vec3& a = vertices[triangles[seed][0]];
    const Vec3& b = vertices[triangles[seed][1]];
    const Vec3& c = vertices[triangles[seed][2]];
    const HeightPlane plane{a, normalize(cross(b - a, c - a))};
    group.clear();
    queue.assign(1, seed);
    taken[seed] = 1;
    while (!queue.empty()) {
      const std::uint32_t t = queue.back();
      queue.pop_back();
      group.push_back(t);
      piece_of[t] = seed;
      for (const std::uint32_t n : across[t]) {
        if (n == kNone || taken[n]) continue;
        const auto& v = triangles[n];
        if (plane.distance(vertices[v[0]]) <= kTerrainPlaneTolerance_m &&
            plane.distance(vertices[v[1]]) <= kTerrainPlaneTolerance_m &&
            plane.distance(vertices[v[2]]) <= kTerrainPlaneTolerance_m) {
          taken[n] = 1;
          queue.push_back(n);
        }
      }
    }
    std::sort(group.begin(), group.end());

    // Step 2: its outline seen from above, within the ground's rectangle.
    PlanarRegion region;
    Box box;
    region.reserve(group.size());
    for (const std::uint32_t t : group) {
      PolygonWithHoles triangle;
      for (const std::uint32_t v : triangles[t]) {
        triangle.outer.push_back({vertices[v].x, vertices[v].y});
        box.add(triangle.outer.back());
      }
      region.push_back(std::move(triangle));
    }
    if (!box.overlaps(ground)) continue;
    if (region.size() > 1) {
      std::optional<PolygonWithHoles> outline = outline_of(terrain, group, piece_of, across, seed);
      region = outline ? PlanarRegion{std::move(*outline)} : region_union(region);
    }
    if (!box.inside(ground)) region = region_intersection(region, rectangle);

    // Step 3: the footprints on it cut out.
    PlanarRegion cut;
    for (std::size_t f = 0; f < footprints.size(); ++f) {
      if (footprint_boxes[f].overlaps(box)) cut.push_back(footprints[f]);
    }
    // One footprint is cut as it is; several are merged first (they may overlap).
    if (cut.size() == 1) region = region_difference(region, cut);
    if (cut.size() > 1) region = region_difference(region, region_union(cut));

    // Step 4: lifted onto the piece's plane.
    for (const PolygonWithHoles& polygon : region) {
      if (!(region_area_m2({polygon}) > 0.0)) continue;
      TerrainPiece piece;
      piece.outer_m = lifted(polygon.outer, plane);
      for (const auto& hole : polygon.holes) piece.holes_m.push_back(lifted(hole, plane));
      pieces.push_back(std::move(piece));
    }
  }
  return pieces;
}

}  // namespace urbanray::mesh
