// The benchmark scenes and rays, shared by the interface and the raw Embree benchmarks so
// that both trace the SAME mesh and the SAME rays: random box cities (patch size 1 m for 4
// boxes, 5 m otherwise), 2^20 cosine-weighted hemisphere rays from wall points (incoherent)
// and a 1024 x 1024 camera image in 4x4 tiles (coherent). Built once per process.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "mesh/mesh.h"
#include "rt/ray.h"
#include "rt/ray_tracer.h"
#include "scene/scene.h"

namespace urbanray::bench {

struct BenchCity {
  scene::Scene scene;
  mesh::Mesh mesh;
  std::vector<rt::Ray> wall_rays;
  std::vector<rt::Ray> camera_rays;
};

// The city of that many boxes, built on first use and kept for the process.
const BenchCity& bench_city(std::size_t building_count);

// The default backend (Embree where built) over bench_city(building_count), cached likewise.
const rt::RayTracer& bench_tracer(std::size_t building_count);

}  // namespace urbanray::bench
