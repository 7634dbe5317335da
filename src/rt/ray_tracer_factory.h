// The one place that picks a ray-tracing backend; the only file with #ifdefs for optional
// backends.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh.h"
#include "rt/ray_tracer.h"
#include "rt/traced_geometry.h"

namespace urbanray::rt {

// Names of the backends compiled into this build, the default first ("embree" where built).
std::vector<std::string> built_backends();
std::string default_backend();

// The backend of that name over the mesh (which must outlive it): over its own primitives, or
// its merged ones (rt/traced_geometry.h; the same hits' patches, a smaller BVH). An unknown
// or unbuilt name throws InputError listing the backends that were built.
std::unique_ptr<RayTracer> make_ray_tracer(std::string_view backend, const mesh::Mesh& mesh,
                                           PrimitiveSet set = PrimitiveSet::patches);

}  // namespace urbanray::rt
