#include "rt/ray_tracer_factory.h"

#include "core/input_error.h"
#include "rt/brute_force_ray_tracer.h"
#ifdef URBANRAY_WITH_EMBREE
#include "rt/embree_ray_tracer.h"
#endif

namespace urbanray::rt {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

}  // namespace

std::vector<std::string> built_backends() {
  std::vector<std::string> names;
#ifdef URBANRAY_WITH_EMBREE
  names.emplace_back("embree");
#endif
  names.emplace_back("brute_force");
  return names;
}

std::string default_backend() { return built_backends().front(); }

std::unique_ptr<RayTracer> make_ray_tracer(std::string_view backend, const mesh::Mesh& mesh,
                                           PrimitiveSet set) {
#ifdef URBANRAY_WITH_EMBREE
  if (backend == "embree") return std::make_unique<EmbreeRayTracer>(mesh, set);
#endif
  if (backend == "brute_force") return std::make_unique<BruteForceRayTracer>(mesh, set);
  throw InputError("unknown ray-tracing backend '" + std::string(backend) +
                   "'; built: " + joined(built_backends()));
}

}  // namespace urbanray::rt
