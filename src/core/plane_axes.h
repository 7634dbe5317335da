// The in-plane axes of a plane given by its unit normal n, by the rule of face.h for free
// surfaces and city-model polygons: u = normalize(cross(z, n)), horizontal (east when the
// plane is horizontal), v = cross(n, u), so that (u, v, n) is right-handed and counter-
// clockwise in (u, v) is counter-clockwise seen from the side n points to.
#pragma once

#include "core/vec.h"

namespace urbanray {

struct PlaneAxes {
  Vec3 u;
  Vec3 v;
};

inline PlaneAxes plane_axes(const Vec3& unit_normal) {
  const Vec3 horizontal = cross(Vec3{0.0, 0.0, 1.0}, unit_normal);
  // |n_z| ~ 1: cross(z, n) vanishes and the plane counts as horizontal.
  const Vec3 u = length(horizontal) < 1e-9 ? Vec3{1.0, 0.0, 0.0} : normalize(horizontal);
  return {u, cross(unit_normal, u)};
}

}  // namespace urbanray
