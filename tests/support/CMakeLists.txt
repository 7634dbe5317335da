# Helpers shared by the tests and the benchmarks: random box cities and ray generators.
# Included as "support/random_city.h" (tests/ is the include root).
add_library(urbanray_test_support STATIC random_city.cpp ray_generators.cpp)
target_include_directories(urbanray_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(urbanray_test_support
  PUBLIC urbanray::core urbanray::materials urbanray::mesh urbanray::rt)
urbanray_target_settings(urbanray_test_support)

# Its own tests, where the test suite is being built (the benchmarks may add this folder
# without it).
if(COMMAND urbanray_test)
  urbanray_test(urbanray_support_tests
    SOURCES support_test.cpp
    DEPS urbanray_test_support)
endif()
