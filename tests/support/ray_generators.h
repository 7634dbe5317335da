// Ray batches for tests and benchmarks: the two workloads of the ray tracers, incoherent
// hemisphere rays leaving walls (view factors, sky view) and coherent camera rays (renderer).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "mesh/mesh.h"
#include "rt/ray.h"

namespace urbanray::support {

// Self-intersection guard of the wall rays: they start on the wall and ignore t < kWallRayTMin.
inline constexpr float kWallRayTMin = 1e-3f;

// count rays from uniform random points on the mesh's wall patches (a patch chosen uniformly,
// then a point uniform by area on its primitives), cosine-weighted about the wall's normal,
// unit length, t in [kWallRayTMin, infinity). The mesh must have wall patches.
std::vector<rt::Ray> hemisphere_rays_from_walls(const mesh::Mesh& mesh, std::size_t count,
                                                std::uint64_t seed);

// A pinhole camera at eye looking at target with z up (the view must not be vertical):
// width x height unit rays through the pixel centres, vertical field of view
// vertical_fov_deg, listed in 4x4 pixel tiles (tiles row-major from the top-left, pixels
// row-major inside a tile; partial tiles at the right and bottom edges), so that every 16
// consecutive rays of a full tile are neighbours.
std::vector<rt::Ray> camera_rays(const Vec3& eye, const Vec3& target, std::size_t width,
                                 std::size_t height, double vertical_fov_deg);

}  // namespace urbanray::support
