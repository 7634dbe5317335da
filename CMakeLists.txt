cmake_minimum_required(VERSION 3.25)
project(urbanray VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(URBANRAY_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(URBANRAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(URBANRAY_BUILD_TESTS "Build the GoogleTest suite" ON)
option(URBANRAY_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(URBANRAY_WITH_EMBREE "Build the Embree 3 ray-tracing backend" ON)

include(cmake/UrbanrayTarget.cmake)

find_package(TBB REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Polygon booleans for city models (core/planar_region.h); GDAL for rasters and zipped models;
# PROJ for the latitude and longitude of a model's origin.
find_package(GEOS 3.9 REQUIRED CONFIG)
find_package(GDAL REQUIRED CONFIG)
find_package(PROJ REQUIRED CONFIG)
find_package(citygml REQUIRED CONFIG)
find_package(tinyobjloader REQUIRED CONFIG)
if(URBANRAY_WITH_EMBREE)
  find_package(embree 3 REQUIRED)
endif()

# Modules, in pipeline order (docs/architecture.md): each is one library target.
add_subdirectory(src/core)
add_subdirectory(src/materials)
add_subdirectory(src/sky)
add_subdirectory(src/scene)
add_subdirectory(src/mesh)
add_subdirectory(src/rt)
add_subdirectory(src/simulation)
add_subdirectory(src/viewfactor)
add_subdirectory(src/radiation)
add_subdirectory(src/energy)
add_subdirectory(src/pipeline)
add_subdirectory(src/output)
add_subdirectory(src/render)
add_subdirectory(src/viewer)
add_subdirectory(apps/urbanray)
add_subdirectory(tools)

if(URBANRAY_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(URBANRAY_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# `cmake --install`: the program, and the resources it reads at start-up where
# core/resource_path.h looks for them (<prefix>/share/urbanray beside <prefix>/bin).
install(TARGETS urbanray RUNTIME DESTINATION bin)
install(DIRECTORY resources/ DESTINATION share/urbanray)
