// The factory: which backends were built, the default, and the error for any other name.
#include "rt/ray_tracer_factory.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/input_error.h"

namespace urbanray::rt {
namespace {

// URBANRAY_EXPECTED_BACKENDS: what CMake configured, e.g. "embree, brute_force".
std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

TEST(RayTracerFactory, ListsTheConfiguredBackendsDefaultFirst) {
  EXPECT_EQ(joined(built_backends()), URBANRAY_EXPECTED_BACKENDS);
  EXPECT_EQ(built_backends().back(), "brute_force");
  EXPECT_EQ(default_backend(), built_backends().front());
}

TEST(RayTracerFactory, DefaultIsEmbreeWhereBuilt) {
  const std::vector<std::string> names = built_backends();
  if (std::find(names.begin(), names.end(), "embree") != names.end()) {
    EXPECT_EQ(default_backend(), "embree");
  } else {
    EXPECT_EQ(default_backend(), "brute_force");
  }
}

TEST(RayTracerFactory, MakesEveryBuiltBackendByName) {
  const mesh::Mesh mesh;
  for (const std::string& name : built_backends()) {
    const std::unique_ptr<RayTracer> tracer = make_ray_tracer(name, mesh);
    ASSERT_NE(tracer, nullptr);
    EXPECT_EQ(tracer->backend_name(), name);
  }
}

TEST(RayTracerFactory, UnknownBackendNamesTheBuiltOnes) {
  const mesh::Mesh mesh;
  for (const std::string name : {"optix", "", "Embree", "brute-force"}) {
    try {
      make_ray_tracer(name, mesh);
      ADD_FAILURE() << "'" << name << "' was accepted";
    } catch (const InputError& error) {
      const std::string expected = "unknown ray-tracing backend '" + name +
                                   "'; built: " + std::string(URBANRAY_EXPECTED_BACKENDS);
      EXPECT_EQ(error.message(), expected);
      EXPECT_STREQ(error.what(), expected.c_str());
    }
  }
}

TEST(RayTracerFactory, OptixMessageReadsAsDocumented) {
  const mesh::Mesh mesh;
  const std::string built = URBANRAY_EXPECTED_BACKENDS;
  if (built != "embree, brute_force") GTEST_SKIP() << "Embree not built";
  try {
    make_ray_tracer("optix", mesh);
    ADD_FAILURE() << "optix was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.message(), "unknown ray-tracing backend 'optix'; built: embree, brute_force");
  }
}

}  // namespace
}  // namespace urbanray::rt
