include(GoogleTest)

# Where the tests look for third-party data when URBANRAY_DATA_DIR is not set at run time
# (README "Test data"): by default the data folder our team keeps beside the checkout.
set(URBANRAY_DEFAULT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Third-party test data used when URBANRAY_DATA_DIR is not set")

# urbanray_test(NAME SOURCES... DEPS...): one GoogleTest executable, registered with CTest.
# Tests find their fixtures through URBANRAY_TEST_DATA_DIR (tests/data), and third-party data
# through support/third_party_data.h: URBANRAY_DATA_DIR at run time, else
# the cache variable URBANRAY_DEFAULT_DATA_DIR.
function(urbanray_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    URBANRAY_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    URBANRAY_DEFAULT_DATA_DIR="${URBANRAY_DEFAULT_DATA_DIR}")
  urbanray_target_settings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# Every module links what it includes and includes only the modules before it in the pipeline
# order (scripts/check-module-dependencies.py reads the CMake files and the #include lines).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME ModuleDependencies.EveryIncludeIsLinkedAndInOrder
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-module-dependencies.py
                 --root ${PROJECT_SOURCE_DIR})

# Every source follows .clang-format (scripts/check-format.sh); clang-format comes with
# scripts/install-dependencies.sh.
find_program(URBANRAY_CLANG_FORMAT NAMES clang-format clang-format-14)
if(URBANRAY_CLANG_FORMAT)
  add_test(NAME Style.EverySourceFollowsClangFormat
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${URBANRAY_CLANG_FORMAT}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

foreach(module IN ITEMS support core materials sky scene mesh rt simulation viewfactor radiation energy pipeline output render viewer cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
