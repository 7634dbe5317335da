# Google Benchmark programs (speed goals are checked here, never by timed tests).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rt_bench.cpp)
  add_executable(urbanray_bench_rt rt_bench.cpp raw_embree_bench.cpp)
  target_link_libraries(urbanray_bench_rt PRIVATE urbanray::rt urbanray_test_support
                        benchmark::benchmark benchmark::benchmark_main)
  if(URBANRAY_WITH_EMBREE)
    target_link_libraries(urbanray_bench_rt PRIVATE embree)
  endif()
  urbanray_target_settings(urbanray_bench_rt)
endif()
