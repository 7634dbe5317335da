// Cutting a trapezoid of the slab decomposition to one row band of the patch grid.
#pragma once

#include "mesh/polygon.h"
#include "mesh/slab_decomposition.h"

namespace urbanray::mesh {

// The part of `trapezoid` with v_lo <= v <= v_hi: a convex polygon of 3 to 6 vertices,
// counter-clockwise, or an empty polygon (size 0) when the part has no area.
//
// It is the intersection of the trapezoid with two half-planes, computed directly rather than
// by Sutherland-Hodgman: the lower side is clamp(bottom(u), v_lo, v_hi) and the upper side
// clamp(top(u), v_lo, v_hi), each a polyline with kinks where its line crosses v_lo or v_hi.
// Kinks are computed from the trapezoid's own corners only, so the cuts of one trapezoid by
// neighbouring bands share their vertices bit for bit (no cracks between patches).
// `tolerance_m`: consecutive vertices closer than this are merged.
ConvexPolygon clip_trapezoid_to_band(const Trapezoid& trapezoid, double v_lo, double v_hi,
                                     double tolerance_m);

}  // namespace urbanray::mesh
