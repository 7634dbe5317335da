#include "mesh/face_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

#include "core/angles.h"
#include "core/check.h"
#include "core/input_error.h"
#include "core/planar_region.h"
#include "core/plane_axes.h"
#include "materials/building_type_registry.h"
#include "mesh/patch_grid.h"
#include "mesh/polygon.h"
#include "mesh/slab_decomposition.h"
#include "mesh/terrain_pieces.h"

namespace urbanray::mesh {
namespace {

constexpr Vec3 kEast{1.0, 0.0, 0.0};
constexpr Vec3 kUp{0.0, 0.0, 1.0};

// Frames whose outline is given in world coordinates get their origin at the corner
// (min u, min v) of the outline's bounding box: the ring is shifted by that corner, which
// makes the ring's minima exactly 0 and its maxima exactly the extent.
struct RingInFrame {
  std::vector<Vec2> ring;
  Vec2 min;
  Vec2 extent;
};
RingInFrame shift_to_bounding_box(std::vector<Vec2> ring) {
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-lo.x, -lo.y};
  for (const Vec2& p : ring) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  for (Vec2& p : ring) p = p - lo;
  return {std::move(ring), lo, hi - lo};
}

std::vector<Vec2> rectangle(Vec2 extent) {
  return {{0.0, 0.0}, {extent.x, 0.0}, {extent.x, extent.y}, {0.0, extent.y}};
}

const scene::Terrain* terrain_of(const scene::Scene& scene) {
  return scene.ground ? scene.ground->terrain.get() : nullptr;
}

// Whether a footprint building stands on the ground (flat or terrain): its footprint is cut
// out of the ground and its walls start there.
bool stands_on_ground(const scene::Building& building) {
  return building.base_height_m == building.ground_height_m;
}

// A ring of a hull polygon seen from above.
std::vector<Vec2> seen_from_above(const std::vector<Vec3>& ring_m) {
  std::vector<Vec2> ring;
  ring.reserve(ring_m.size());
  for (const Vec3& p : ring_m) ring.push_back({p.x, p.y});
  return ring;
}

// The bottom edge of a wall from a to b of a building standing on a terrain: the terrain's
// height above the base along it (Terrain::heights_along, every half terrain spacing: exact
// for the terrain's planar triangles up to that step), as face coordinates (u, v), from u = 0
// to u = length. Heights are kept below the wall's top; none when the terrain is flat along
// the whole wall.
std::optional<std::vector<Vec2>> terrain_profile(const scene::Terrain& terrain,
                                                 const scene::Building& building, Vec2 a, Vec2 b,
                                                 double length_m) {
  const std::vector<std::optional<double>> heights = terrain.heights_along(a, b);
  const double steps = static_cast<double>(heights.size() - 1);
  std::vector<Vec2> profile;
  profile.reserve(heights.size());
  bool flat = true;
  for (std::size_t k = 0; k < heights.size(); ++k) {
    const double s = static_cast<double>(k) / steps;
    const double above_m = heights[k].value_or(0.0) - building.base_height_m;
    // A wall is at least a millimetre tall everywhere, so its outline stays simple.
    const double v_m = std::clamp(above_m, 0.0, building.height_m - 1e-3);
    if (v_m > 1e-9) flat = false;
    profile.push_back({length_m * s, v_m});
  }
  if (flat) return std::nullopt;
  return profile;
}

// A wall over footprint edge a -> b: u along the edge, v up, normal = cross(u, v), which
// points out of a counter-clockwise footprint (to the right of a -> b seen from above). On a
// terrain its bottom follows the ground (terrain_profile).
Face wall_face(const scene::Building& building, Vec2 a, Vec2 b,
               const scene::Terrain* terrain = nullptr) {
  const Vec2 along = b - a;
  const double length_m = length(along);
  Face face;
  face.kind = SurfaceKind::wall;
  face.building_id = building.id;
  face.material = building.wall_material;
  face.frame.u_axis = {along.x / length_m, along.y / length_m, 0.0};
  face.frame.v_axis = kUp;
  face.frame.normal = cross(face.frame.u_axis, face.frame.v_axis);
  face.frame.origin = {a.x, a.y, building.base_height_m};
  face.extent_m = {length_m, building.height_m};
  std::optional<std::vector<Vec2>> bottom;
  if (terrain != nullptr && stands_on_ground(building)) {
    bottom = terrain_profile(*terrain, building, a, b, length_m);
  }
  if (!bottom) {
    face.outline.included.push_back(rectangle(face.extent_m));
    face.area_m2 = length_m * building.height_m;
    return face;
  }
  std::vector<Vec2> ring = std::move(*bottom);
  ring.push_back({length_m, building.height_m});
  ring.push_back({0.0, building.height_m});
  face.area_m2 = std::abs(signed_area(ring));
  face.outline.included.push_back(std::move(ring));
  return face;
}

// The roof: normal up, u at roof_u_axis_deg counter-clockwise from east, v 90 degrees
// counter-clockwise from u; the footprint in those coordinates is the outline.
Face roof_face(const scene::Building& building) {
  const double angle_rad = radians(building.roof_u_axis_deg);
  const Vec3 u_axis{std::cos(angle_rad), std::sin(angle_rad), 0.0};
  const Vec3 v_axis{-u_axis.y, u_axis.x, 0.0};
  std::vector<Vec2> ring;
  ring.reserve(building.footprint_m.size());
  for (const Vec2& p : building.footprint_m) {
    ring.push_back({p.x * u_axis.x + p.y * u_axis.y, p.x * v_axis.x + p.y * v_axis.y});
  }
  RingInFrame shifted = shift_to_bounding_box(std::move(ring));

  Face face;
  face.kind = SurfaceKind::roof;
  face.building_id = building.id;
  face.material = building.roof_material;
  face.frame.u_axis = u_axis;
  face.frame.v_axis = v_axis;
  face.frame.normal = kUp;
  face.frame.origin =
      u_axis * shifted.min.x + v_axis * shifted.min.y + Vec3{0.0, 0.0, building.top_m()};
  face.extent_m = shifted.extent;
  face.area_m2 = std::abs(signed_area(shifted.ring));
  face.outline.included.push_back(std::move(shifted.ring));
  for (const std::vector<Vec2>& hole : building.footprint_holes_m) {
    std::vector<Vec2> hole_ring;
    hole_ring.reserve(hole.size());
    for (const Vec2& p : hole) {
      hole_ring.push_back(Vec2{p.x * u_axis.x + p.y * u_axis.y, p.x * v_axis.x + p.y * v_axis.y} -
                          shifted.min);
    }
    face.area_m2 -= std::abs(signed_area(hole_ring));
    face.outline.excluded.push_back(std::move(hole_ring));
  }
  return face;
}

// The frame of a plane polygon given in world coordinates: normal by Newell's method
// (counter-clockwise is the front), u = normalize(cross(z, n)) or east when the polygon is
// horizontal, v = cross(n, u); the origin on the plane through the outer ring's mean point, at
// the corner (min u, min v) of the outline. Holes are projected onto the same plane.
struct PlaneOutline {
  FaceFrame frame;
  Vec2 extent_m;
  FaceOutline outline;
  double area_m2 = 0.0;
};
std::optional<PlaneOutline> plane_outline(const std::vector<Vec3>& outer,
                                          const std::vector<std::vector<Vec3>>& holes) {
  const Vec3 newell = newell_normal(outer);
  const double twice_area = length(newell);
  if (!(twice_area > 0.0) || !std::isfinite(twice_area)) return std::nullopt;
  const Vec3 normal = newell / twice_area;
  const auto [u_axis, v_axis] = plane_axes(normal);

  const Vec3 anchor = outer.front();
  double offset_m = 0.0;
  auto project = [&](const std::vector<Vec3>& points) {
    std::vector<Vec2> ring;
    ring.reserve(points.size());
    for (const Vec3& p : points) {
      const Vec3 d = p - anchor;
      ring.push_back({dot(d, u_axis), dot(d, v_axis)});
    }
    return ring;
  };
  for (const Vec3& p : outer) offset_m += dot(p - anchor, normal);
  offset_m /= static_cast<double>(outer.size());
  RingInFrame shifted = shift_to_bounding_box(project(outer));

  PlaneOutline result;
  result.frame.u_axis = u_axis;
  result.frame.v_axis = v_axis;
  result.frame.normal = normal;
  result.frame.origin =
      anchor + u_axis * shifted.min.x + v_axis * shifted.min.y + normal * offset_m;
  result.extent_m = shifted.extent;
  result.area_m2 = std::abs(signed_area(shifted.ring));
  result.outline.included.push_back(std::move(shifted.ring));
  for (const auto& hole : holes) {
    std::vector<Vec2> ring = project(hole);
    for (Vec2& p : ring) p = p - shifted.min;
    result.area_m2 -= std::abs(signed_area(ring));
    result.outline.excluded.push_back(std::move(ring));
  }
  return result;
}

// A free surface: the frame of plane_outline.
Face free_face(const scene::Surface& surface, std::uint32_t surface_index) {
  std::optional<PlaneOutline> plane = plane_outline(surface.polygon_m, {});
  if (!plane) {
    throw InputError(surface.where, "<surface name=\"" + surface.name +
                                        "\">: the polygon has no area (its vertices are "
                                        "collinear), so it has no front side");
  }
  Face face;
  face.kind = SurfaceKind::free;
  face.surface_index = surface_index;
  face.material = surface.material;
  face.frame = plane->frame;
  face.extent_m = plane->extent_m;
  face.area_m2 = plane->area_m2;
  face.outline = std::move(plane->outline);
  return face;
}

// Floors of a hull that lie on the ground (within this height) touch it and are no faces.
constexpr double kFloorOnGround_m = 0.01;
// On a terrain, a floor lies on the ground when none of its vertices is farther above the
// terrain beneath it than this: a model's ground surface and the terrain are measured apart
// (the building's footprint height and the relief, often by centimetres to decimetres),
// while the lowest floors that are not on the ground - passages, overhangs - are storeys up.
constexpr double kFloorOnTerrain_m = 0.5;
bool is_floor_on_ground(const scene::Scene& scene, const scene::HullPolygon& polygon) {
  if (!scene.ground || polygon.kind != scene::HullSurfaceKind::floor) return false;
  if (const scene::Terrain* terrain = terrain_of(scene)) {
    for (const Vec3& p : polygon.outer_m) {
      const std::optional<double> ground_m = terrain->height_at({p.x, p.y});
      if (!ground_m || p.z > *ground_m + kFloorOnTerrain_m) return false;
    }
    return true;
  }
  double highest_m = -std::numeric_limits<double>::infinity();
  for (const Vec3& p : polygon.outer_m) highest_m = std::max(highest_m, p.z);
  return highest_m <= kFloorOnGround_m;
}
// Walls of a hull whose normal is within this of horizontal (|n_z| below it) carry windows.
constexpr double kWindowedWallMaxNormalZ = 0.05;

// The faces of a building given as a hull (a city model's building): one per polygon, in
// the plane_outline frame, walls of a typed building with its windows; floors on the ground
// are left out.
void add_hull_faces(const scene::Scene& scene, const scene::Building& building,
                    std::vector<Face>& faces) {
  for (const scene::HullPolygon& polygon : building.hull) {
    if (is_floor_on_ground(scene, polygon)) continue;
    std::optional<PlaneOutline> plane = plane_outline(polygon.outer_m, polygon.holes_m);
    UR_CHECK(plane.has_value(), "hull polygons have an area (checked when imported)");
    Face face;
    // Undersides of overhangs are part of the envelope as walls are (the energy balance
    // treats walls and roofs alike; only the ground differs).
    face.kind =
        polygon.kind == scene::HullSurfaceKind::roof ? SurfaceKind::roof : SurfaceKind::wall;
    face.building_id = building.id;
    face.material = polygon.material.value_or(polygon.kind == scene::HullSurfaceKind::roof
                                                  ? building.roof_material
                                                  : building.wall_material);
    face.frame = plane->frame;
    face.extent_m = plane->extent_m;
    face.area_m2 = plane->area_m2;
    face.outline = std::move(plane->outline);
    if (polygon.kind == scene::HullSurfaceKind::wall && building.building_type &&
        scene.building_types != nullptr &&
        std::abs(face.frame.normal.z) < kWindowedWallMaxNormalZ) {
      face.layout =
          materials::FaceLayout::windowed(scene.building_types->type(*building.building_type),
                                          face.extent_m, building.wall_material);
    }
    faces.push_back(std::move(face));
  }
}

// The ground: u east, v north, origin at (x0, y0, 0); its rectangle minus the footprints of
// the buildings standing on it (base_height_m == 0).
Face ground_face(const scene::Scene& scene) {
  const scene::Ground& ground = *scene.ground;
  Face face;
  face.kind = SurfaceKind::ground;
  face.material = ground.material;
  face.frame.u_axis = kEast;
  face.frame.v_axis = {0.0, 1.0, 0.0};
  face.frame.normal = kUp;
  face.frame.origin = {ground.x0_m, ground.y0_m, 0.0};
  face.extent_m = {ground.x1_m - ground.x0_m, ground.y1_m - ground.y0_m};
  face.outline.included.push_back(rectangle(face.extent_m));
  // Each footprint with its courtyards is one excluded region; a hull building's footprint
  // is each of its floors on the ground.
  auto exclude = [&](const std::vector<Vec2>& ring_m, std::uint32_t region) {
    std::vector<Vec2> ring;
    ring.reserve(ring_m.size());
    for (const Vec2& p : ring_m) ring.push_back({p.x - ground.x0_m, p.y - ground.y0_m});
    face.outline.excluded.push_back(std::move(ring));
    face.outline.excluded_region.push_back(region);
  };
  std::uint32_t region = 0;
  for (const scene::Building& building : scene.buildings) {
    if (!stands_on_ground(building)) continue;
    if (building.hull.empty()) {
      exclude(building.footprint_m, region);
      for (const auto& hole : building.footprint_holes_m) exclude(hole, region);
      ++region;
      continue;
    }
    for (const scene::HullPolygon& polygon : building.hull) {
      if (!is_floor_on_ground(scene, polygon)) continue;
      exclude(seen_from_above(polygon.outer_m), region);
      for (const auto& hole : polygon.holes_m) exclude(seen_from_above(hole), region);
      ++region;
    }
  }
  face.area_m2 = region_area(
      face.outline, make_patch_grid(face.extent_m, scene.settings.patch_size_m).u_bounds_m);
  if (ground.land_cover) {
    // Face coordinates run east and north from (x0, y0).
    face.layout = materials::FaceLayout::gridded(
        ground.land_cover, materials::GridPlacement{{ground.x0_m, ground.y0_m}}, ground.material);
  }
  return face;
}

// The ground on a terrain: one face per planar piece (terrain_pieces.h) in the plane_outline
// frame, the footprints of the buildings standing on it cut out (a footprint building's
// outline, a hull building's floors on the ground), the land cover placed by the frame seen
// from above.
void add_terrain_ground_faces(const scene::Scene& scene, std::vector<Face>& faces) {
  const scene::Ground& ground = *scene.ground;
  PlanarRegion footprints;
  for (const scene::Building& building : scene.buildings) {
    if (building.hull.empty()) {
      if (stands_on_ground(building))
        footprints.push_back({building.footprint_m, building.footprint_holes_m});
      continue;
    }
    for (const scene::HullPolygon& polygon : building.hull) {
      if (!is_floor_on_ground(scene, polygon)) continue;
      PolygonWithHoles floor{seen_from_above(polygon.outer_m), {}};
      for (const auto& hole : polygon.holes_m) floor.holes.push_back(seen_from_above(hole));
      footprints.push_back(std::move(floor));
    }
  }
  for (const TerrainPiece& piece : terrain_pieces(*ground.terrain, {ground.x0_m, ground.y0_m},
                                                  {ground.x1_m, ground.y1_m}, footprints)) {
    std::optional<PlaneOutline> plane = plane_outline(piece.outer_m, piece.holes_m);
    if (!plane) continue;  // no area left after the cut
    Face face;
    face.kind = SurfaceKind::ground;
    face.material = ground.material;
    face.frame = plane->frame;
    face.extent_m = plane->extent_m;
    face.area_m2 = plane->area_m2;
    face.outline = std::move(plane->outline);
    if (ground.land_cover) {
      const FaceFrame& f = face.frame;
      face.layout = materials::FaceLayout::gridded(
          ground.land_cover,
          materials::GridPlacement{
              {f.origin.x, f.origin.y}, {f.u_axis.x, f.u_axis.y}, {f.v_axis.x, f.v_axis.y}},
          ground.material);
    }
    faces.push_back(std::move(face));
  }
}

}  // namespace

std::vector<Face> build_faces(const scene::Scene& scene) {
  std::vector<Face> faces;
  for (const scene::Building& building : scene.buildings) {
    if (!building.hull.empty()) {
      add_hull_faces(scene, building, faces);
      continue;
    }
    const auto& footprint = building.footprint_m;
    UR_CHECK_GE(footprint.size(), 3, "a footprint has at least 3 points");
    UR_CHECK_GT(signed_area(footprint), 0.0, "footprints are counter-clockwise seen from above");
    // One wall per edge of the footprint, then of each courtyard: a courtyard's ring runs
    // clockwise, so the right of each edge - where wall_face's normal points - is the yard.
    auto add_walls_along = [&](const std::vector<Vec2>& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 a = ring[i];
        const Vec2 b = ring[(i + 1) % ring.size()];
        if (a == b) continue;  // a repeated point makes no wall
        faces.push_back(wall_face(building, a, b, terrain_of(scene)));
        // Walls of a typed building carry its windows (materials/face_layout.h). The wall
        // between the windows is the building's wall material: the type's base material
        // unless the building names its own (scene-format.md).
        if (building.building_type && scene.building_types != nullptr) {
          faces.back().layout =
              materials::FaceLayout::windowed(scene.building_types->type(*building.building_type),
                                              faces.back().extent_m, building.wall_material);
        }
      }
    };
    add_walls_along(footprint);
    for (const std::vector<Vec2>& hole : building.footprint_holes_m) add_walls_along(hole);
    faces.push_back(roof_face(building));
  }
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    faces.push_back(free_face(scene.surfaces[s], static_cast<std::uint32_t>(s)));
  }
  if (scene.ground && scene.ground->terrain) {
    add_terrain_ground_faces(scene, faces);
  } else if (scene.ground) {
    faces.push_back(ground_face(scene));
  }
  for (std::size_t i = 0; i < faces.size(); ++i) {
    faces[i].id = static_cast<std::uint32_t>(i);
    if (faces[i].layout.is_uniform())
      faces[i].layout = materials::FaceLayout::uniform(faces[i].material);
  }
  return faces;
}

}  // namespace urbanray::mesh
