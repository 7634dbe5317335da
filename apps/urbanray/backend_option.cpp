#include "apps/urbanray/backend_option.h"

#include "rt/ray_tracer_factory.h"

namespace urbanray::cli {

void add_backend_option(CLI::App& command, std::string& backend) {
  backend = rt::default_backend();
  std::string built;
  for (const auto& name : rt::built_backends()) built += (built.empty() ? "" : ", ") + name;
  command.add_option("--backend", backend, "Ray-tracing backend; built: " + built)
      ->capture_default_str();
}

}  // namespace urbanray::cli
