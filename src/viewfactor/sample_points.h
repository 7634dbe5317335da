// Sample points on every patch, from which shadow and hemisphere rays start.
//
// Layout: a stratified, jittered N x N grid over the patch's cell (its (u, v) rectangle in
// face coordinates). A stratum's jittered point that falls outside the clipped patch (the
// union of the patch's primitives) is re-drawn from the same stratum, up to
// kRedrawsPerStratum times from the patch's own random stream; a stratum that never lands
// inside (it lies wholly or almost wholly outside the clipped patch) is dropped. Every
// accepted point has equal weight within its element. A patch whose strata all miss (a
// sliver) gets one point at the centre of its first primitive, so every element has points.
// Deterministic: patch p draws from RandomStream(seed, kSamplePointStream, p).
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "mesh/element.h"
#include "mesh/mesh.h"

namespace urbanray::viewfactor {

inline constexpr int kRedrawsPerStratum = 16;

struct SamplePoint {
  Vec3 position_m;  // world, on the patch
  Vec3 normal;      // the face's unit normal
  Vec2 face_uv_m;   // face coordinates
  std::uint32_t patch_id = 0;
  std::uint32_t element_id = 0;
};

struct SamplePoints {
  // Within a patch the points are grouped by element, so every element's points are contiguous.
  std::vector<SamplePoint> points;  // grouped by patch, patches in increasing id order
  // Points of patch p are points[first_point_of_patch[p], first_point_of_patch[p+1]).
  std::vector<std::uint32_t> first_point_of_patch;
  std::vector<std::uint32_t> points_per_element;  // count of points in each element
};

SamplePoints make_sample_points(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                int grid_n, std::uint64_t seed);

}  // namespace urbanray::viewfactor
