// Random test scenes of loose primitives and random rays through them, for the agreement and
// thread-safety tests. Deterministic for a seed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "mesh/mesh.h"
#include "rt/ray.h"
#include "support/random.h"

namespace urbanray::rt::testing {

// A unit vector uniform on the sphere (Archimedes: z uniform in [-1, 1]).
Vec3 random_unit_vector(support::Random& random);

// count primitives (about 70% parallelogram quads, 30% triangles) 0.5-3 m across, each its
// own face and patch, centred uniformly in [-10, 10]^3 with uniform random orientations.
mesh::Mesh make_random_primitive_mesh(std::uint64_t seed, std::size_t count);

// count rays from origins uniform in [-12, 12]^3: half aimed at a random point of a random
// primitive, half in uniform random directions; direction lengths 0.5-2; t_min 0 for 80%
// (else uniform in [0, 5]), t_max infinite for 70% (else t_min + uniform [0, 30]).
std::vector<Ray> make_random_rays(const mesh::Mesh& mesh, std::uint64_t seed, std::size_t count);

// A point uniform by area on primitive `id` (split as Embree splits quads).
Vec3 random_point_on_primitive(const mesh::Mesh& mesh, std::uint32_t id, support::Random& random);

}  // namespace urbanray::rt::testing
