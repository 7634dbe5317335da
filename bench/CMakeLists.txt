# Google Benchmark programs (speed goals are checked here, never by timed tests).
# urbanray_bench_rt: rays per second through the RayTracer interface (rt_bench.cpp) and
# through raw Embree on the same mesh and rays (raw_embree_bench.cpp), side by side.
if(NOT TARGET urbanray_test_support)
  # Benchmarks built without the test suite still need the city and ray generators.
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_CURRENT_BINARY_DIR}/support)
endif()

set(urbanray_bench_rt_sources bench_main.cpp rt_bench.cpp bench_cities.cpp viewfactor_bench.cpp)
if(URBANRAY_WITH_EMBREE)
  list(APPEND urbanray_bench_rt_sources raw_embree_bench.cpp)
endif()
add_executable(urbanray_bench_rt ${urbanray_bench_rt_sources})
target_link_libraries(urbanray_bench_rt PRIVATE urbanray::rt urbanray::mesh urbanray::viewfactor
                      urbanray_test_support
                      TBB::tbb benchmark::benchmark)
if(URBANRAY_WITH_EMBREE)
  target_link_libraries(urbanray_bench_rt PRIVATE embree)
  target_compile_definitions(urbanray_bench_rt PRIVATE URBANRAY_BENCH_RAW_EMBREE)
endif()
urbanray_target_settings(urbanray_bench_rt)

# urbanray_bench_sky: sun positions (and sunrise/transit/sunset sets) per second.
add_executable(urbanray_bench_sky sky_bench.cpp)
target_link_libraries(urbanray_bench_sky PRIVATE urbanray::sky benchmark::benchmark)
urbanray_target_settings(urbanray_bench_sky)

# urbanray_bench_physics: one step of shortwave, longwave and energy balance on cities of
# ~10^3 to ~10^6 elements, with bytes per element (docs/performance.md).
add_executable(urbanray_bench_physics physics_bench.cpp)
target_link_libraries(urbanray_bench_physics PRIVATE urbanray::radiation urbanray::energy
                      urbanray::viewfactor urbanray::simulation urbanray_test_support
                      benchmark::benchmark TBB::tbb)
urbanray_target_settings(urbanray_bench_physics)

# urbanray_bench_material_detail: the cost of material detail against the uniform model
# (docs/material-detail.md).
add_executable(urbanray_bench_material_detail material_detail_bench.cpp)
target_link_libraries(urbanray_bench_material_detail PRIVATE urbanray::radiation
                      urbanray::viewfactor urbanray::mesh urbanray::rt urbanray::materials
                      urbanray_test_support benchmark::benchmark)
urbanray_target_settings(urbanray_bench_material_detail)

# urbanray_bench_render: visual and false-colour frames (1 sample per pixel) of pseudo-urban
# box cities, by image size and building count (docs/rendering.md, "Speed").
add_executable(urbanray_bench_render render_bench.cpp)
target_link_libraries(urbanray_bench_render PRIVATE urbanray::render urbanray::rt urbanray::mesh
                      urbanray::materials urbanray::scene urbanray::sky urbanray_test_support
                      benchmark::benchmark TBB::tbb)
urbanray_target_settings(urbanray_bench_render)

# urbanray_bench_run: a run through the library call of `urbanray run` (pipeline/run.h), whole
# on the bundled canyon and one step of every model on random box cities.
add_executable(urbanray_bench_run run_bench.cpp)
target_link_libraries(urbanray_bench_run PRIVATE urbanray::pipeline urbanray::scene urbanray::sky
                      urbanray_test_support benchmark::benchmark)
target_compile_definitions(urbanray_bench_run PRIVATE
  URBANRAY_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
urbanray_target_settings(urbanray_bench_run)

# urbanray_bench_city_import: a city model from its text to the mesh (CityJSON parse, polygon
# cleaning, local frame, faces, party walls, patches), on Den Haag (third-party data) and on
# generated models of 1,000 to 10,000 buildings, with the mesh's memory per face.
add_executable(urbanray_bench_city_import city_import_bench.cpp)
target_link_libraries(urbanray_bench_city_import PRIVATE urbanray::scene urbanray::mesh
                      benchmark::benchmark)
target_compile_definitions(urbanray_bench_city_import PRIVATE
  URBANRAY_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
urbanray_target_settings(urbanray_bench_city_import)
