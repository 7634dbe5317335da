// Party walls: where two buildings (or two parts of one) touch, a wall of one lies on a wall
// of the other, facing it. Those parts see neither sky nor street: simulated as outdoor
// walls they would take no radiation yet give heat to the air. Here they are cut out of both
// faces; what remains of each face is its exposed part. The hidden parts are no faces at all,
// so they exchange nothing: adiabatic party walls (docs/physics.md, "Shared walls").
#pragma once

#include <cstddef>
#include <vector>

#include "core/planar_region.h"
#include "mesh/face.h"

namespace urbanray::mesh {

// Faces count as lying on each other when their normals are opposite within 1 degree and
// their planes are within kSharedPlaneTolerance_m; overlaps smaller than kMinSharedArea_m2
// are rounding and are kept.
inline constexpr double kSharedPlaneTolerance_m = 0.01;
inline constexpr double kSharedNormalTolerance_deg = 1.0;
inline constexpr double kMinSharedArea_m2 = 1e-4;

struct SharedWallReport {
  std::size_t face_pairs = 0;    // pairs of faces found touching
  std::size_t faces_cut = 0;     // faces left with their exposed part
  std::size_t faces_hidden = 0;  // faces hidden entirely, removed
  double hidden_area_m2 = 0.0;   // area taken off all faces (both sides of each contact)
};

// The outline's region as polygons with holes (its included rings minus its excluded ones).
PlanarRegion outline_region(const FaceOutline& outline);
// An outline of the region: each polygon's outer ring included, its holes excluded.
FaceOutline region_outline(const PlanarRegion& region);

// Cuts the touching parts out of every pair of building faces (walls, roofs, floors of
// different buildings) that lie on each other, removes faces left without area, and
// renumbers Face::id to the faces' new indices. Faces keep their frames and extents.
SharedWallReport cut_shared_walls(std::vector<Face>& faces);

}  // namespace urbanray::mesh
