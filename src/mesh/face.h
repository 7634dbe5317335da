// Faces: the planar polygons of walls, roofs, free surfaces and the ground, each with its own
// frame. Windows and every other sub-patch detail are laid out in face coordinates (u, v).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/vec.h"
#include "materials/face_layout.h"
#include "materials/material_catalog.h"

namespace urbanray::mesh {

enum class SurfaceKind : std::uint8_t { wall, roof, ground, free };
std::string_view to_string(SurfaceKind kind);

// A right-handed orthonormal frame with normal = cross(u_axis, v_axis). World point of face
// coordinates (u, v): origin + u * u_axis + v * v_axis.
//  - walls: u horizontal along the wall, left to right seen from outside; v straight up;
//    origin at the bottom-left corner seen from outside.
//  - roofs: normal up; u along the building's roof_u_axis_deg (east for footprint buildings),
//    v 90 degrees counter-clockwise from it; the ground: u east, v north.
//  - free surfaces: u = normalize(cross(z, normal)) (east when the surface is horizontal),
//    v = cross(normal, u).
// For roofs, the ground and free surfaces the origin is the corner (min u, min v) of the
// bounding box of the outline, so that face coordinates run from 0 to the extent.
struct FaceFrame {
  Vec3 origin;
  Vec3 u_axis;
  Vec3 v_axis;
  Vec3 normal;

  Vec3 to_world(Vec2 uv) const { return origin + u_axis * uv.x + v_axis * uv.y; }
  Vec2 to_face(const Vec3& p) const {
    const Vec3 d = p - origin;
    return {dot(d, u_axis), dot(d, v_axis)};
  }
};

// The face's outline in face coordinates: a region given as rings. A point belongs to the
// face when it is inside at least one ring of `included` and inside no excluded region; the
// rings of one excluded region count by even-odd. Walls, roofs and free surfaces have one
// included ring per polygon and their holes (courtyards, the cut-out part of a party wall) as
// excluded rings; the ground has its rectangle included and every building footprint on it
// excluded, a footprint and its courtyards as one region (footprints may overlap each other
// and the ground's edge).
struct FaceOutline {
  std::vector<std::vector<Vec2>> included;
  std::vector<std::vector<Vec2>> excluded;
  // The excluded region of each excluded ring, when rings share one; empty: every excluded
  // ring is a region of its own.
  std::vector<std::uint32_t> excluded_region;

  std::uint32_t region_of_excluded(std::size_t ring) const {
    return excluded_region.empty() ? static_cast<std::uint32_t>(ring) : excluded_region[ring];
  }
};

struct Face {
  std::uint32_t id = 0;
  SurfaceKind kind = SurfaceKind::wall;
  std::optional<int> building_id;              // walls and roofs
  std::optional<std::uint32_t> surface_index;  // free surfaces: index into Scene::surfaces
  materials::MaterialId material;              // the base material (the whole face with detail off)
  // What the face is made of at each (u, v): windows of its building's type on walls, else
  // uniformly `material`.
  materials::FaceLayout layout;
  FaceFrame frame;
  Vec2 extent_m;  // the outline lies within [0, extent.x] x [0, extent.y]
  FaceOutline outline;
  double area_m2 = 0.0;  // area of the outline region
};

}  // namespace urbanray::mesh
