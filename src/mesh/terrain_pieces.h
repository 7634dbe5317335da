// The ground of a terrain as planar pieces: its triangles merged where they lie in one plane
// (so a flat or evenly sloping ground is one face, not thousands of triangles), clipped to the
// ground's rectangle, with the footprints of the buildings standing on it cut out. The face
// builder makes each piece a ground face.
#pragma once

#include <vector>

#include "core/planar_region.h"
#include "core/vec.h"
#include "scene/terrain.h"

namespace urbanray::mesh {

// A triangle joins a piece when each of its vertices is within this distance of the plane of
// the piece's first triangle (measured along the plane's normal). Pieces are lifted onto that
// plane, so where two pieces meet their edges may part by up to this much: a gap rays pass
// through with a probability of the order of (gap / piece size), far below the sampling error.
inline constexpr double kTerrainPlaneTolerance_m = 0.005;

// A planar polygon with holes: the outer ring counter-clockwise seen from above (its normal
// points up), holes clockwise, no repeated closing points.
struct TerrainPiece {
  std::vector<Vec3> outer_m;
  std::vector<std::vector<Vec3>> holes_m;
};

// The pieces of `terrain` over the rectangle [lower, upper] minus `footprints` (seen from
// above; they may overlap each other and the rectangle's edge). Deterministic: the order
// follows the terrain's triangles.
std::vector<TerrainPiece> terrain_pieces(const scene::Terrain& terrain, Vec2 lower_m, Vec2 upper_m,
                                         const PlanarRegion& footprints);

}  // namespace urbanray::mesh
