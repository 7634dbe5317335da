// Checks every mesh must pass, as GoogleTest expectations: area closure, patches within
// their cells and on their face's plane, full cells as one quad, primitive orientation and
// bookkeeping, orthonormal right-handed frames.
#pragma once

#include <span>
#include <vector>

#include "core/vec.h"
#include "mesh/mesh.h"

namespace urbanray::mesh::testing {

// Sum of each face's patch areas equals its area within `relative` (and faces with area have
// patches).
void expect_patch_area_closure(const Mesh& mesh, double relative = 1e-9);

// Cells at most patch_size_m on a side, inside the face's extent; patch ids in face order then
// row-major; every primitive vertex inside its patch's cell and on the face plane; full cells
// one quad equal to the cell rectangle; patch areas at most the cell area; centroids inside
// cells.
void expect_patches_fit_cells(const Mesh& mesh, double patch_size_m);

// primitive_patch agrees with first_primitive / primitive_count, primitives are planar convex
// and counter-clockwise seen from the front (their normal is the face normal).
void expect_primitives_consistent(const Mesh& mesh);

// Right-handed orthonormal frames, normal = cross(u, v), to_world / to_face round trip.
void expect_frames_orthonormal(const Mesh& mesh);

// All of the above.
void expect_mesh_invariants(const Mesh& mesh, double patch_size_m);

// Even-odd point-in-polygon test (W. R. Franklin's PNPOLY crossing test).
bool inside_ring(std::span<const Vec2> ring, Vec2 p);
// Whether p (face coordinates) is in the face's region by the rule of face.h.
bool inside_outline(const FaceOutline& outline, Vec2 p);

// Distinct vertices of a primitive in face coordinates (3 for a triangle quad, else 4).
std::vector<Vec2> primitive_in_face(const Mesh& mesh, std::size_t primitive, const Face& face);

}  // namespace urbanray::mesh::testing
