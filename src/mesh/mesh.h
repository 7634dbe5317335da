// The mesh of a scene: faces, their patches, and the primitives the ray tracers intersect.
// Primitives are planar convex quads (Embree's RTC_GEOMETRY_TYPE_QUAD layout); a triangle is
// stored as a quad whose last vertex repeats its third (v2 == v3). Vertices are listed
// counter-clockwise seen from the face's front (normal) side. A primitive id maps to its
// patch through primitive_patch in O(1), and a hit point maps back to face (u, v) through
// the patch's face frame.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "mesh/face.h"
#include "mesh/patch.h"
#include "mesh/shared_walls.h"
#include "scene/scene.h"

namespace urbanray::mesh {

struct Mesh {
  std::vector<Face> faces;
  std::vector<Patch> patches;
  std::vector<Vec3f> vertices;                           // world coordinates
  std::vector<std::array<std::uint32_t, 4>> primitives;  // indices into vertices
  std::vector<std::uint32_t> primitive_patch;            // primitive -> patch id
  SharedWallReport shared_walls;  // the party walls cut out of the faces (shared_walls.h)

  // Triangles the primitives represent: 2 per quad, 1 per quad with v2 == v3.
  std::size_t triangle_count() const;
  const Face& face_of_patch(std::uint32_t patch_id) const {
    return faces[patches[patch_id].face_id];
  }
};

// Faces of every wall, roof, free surface and the ground, their shared parts cut out
// (shared_walls.h), patches at most
// scene.settings.patch_size_m on a side, and their primitives.
Mesh build_mesh(const scene::Scene& scene);

}  // namespace urbanray::mesh
