// Third-party data files the tests read (README "Test data": weather files, city models,
// measurements made by others, never copied into the repository). They are found in one
// place: the folder the environment variable URBANRAY_DATA_DIR names, else the build's
// default (URBANRAY_DEFAULT_DATA_DIR, set by tests/CMakeLists.txt to the data folder beside
// the source tree) when it exists. A test that needs a file starts with
//
//   UR_REQUIRE_THIRD_PARTY_DATA(epw, "weather/USA_CO_Golden-NREL.724666_TMY3.epw");
//
// which declares `epw` (its full path) and, when the file is not there, skips the test with a
// message naming the file and the variable; with URBANRAY_REQUIRE_DATA=1 (CI) it fails
// instead, so that a missing file cannot pass unnoticed where the data is meant to be.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#ifndef URBANRAY_DEFAULT_DATA_DIR
#define URBANRAY_DEFAULT_DATA_DIR ""
#endif

namespace urbanray::test_data {

// The data folder: URBANRAY_DATA_DIR when set and not empty, else the build's default.
inline std::filesystem::path third_party_data_dir() {
  const char* variable = std::getenv("URBANRAY_DATA_DIR");
  if (variable != nullptr && *variable != '\0') return variable;
  return URBANRAY_DEFAULT_DATA_DIR;
}

// The full path of a file given relative to the data folder ("weather/x.epw").
inline std::filesystem::path third_party_data_path(std::string_view relative) {
  return third_party_data_dir() / relative;
}

// Whether a missing file fails the test rather than skipping it (URBANRAY_REQUIRE_DATA=1).
inline bool third_party_data_required() {
  const char* variable = std::getenv("URBANRAY_REQUIRE_DATA");
  return variable != nullptr && std::string_view(variable) == "1";
}

inline std::string missing_third_party_data_message(const std::filesystem::path& path) {
  return "third-party data file missing: " + path.string() +
         " (set URBANRAY_DATA_DIR to the folder holding it; README \"Test data\")";
}

}  // namespace urbanray::test_data

// Declares `variable` (a std::filesystem::path) as the data file `relative`; skips the test
// when it is missing, or fails it under URBANRAY_REQUIRE_DATA=1. Use in a test body.
#define UR_REQUIRE_THIRD_PARTY_DATA(variable, relative)                                          \
  const std::filesystem::path variable = ::urbanray::test_data::third_party_data_path(relative); \
  if (!std::filesystem::is_regular_file(variable)) {                                             \
    if (::urbanray::test_data::third_party_data_required()) {                                    \
      FAIL() << ::urbanray::test_data::missing_third_party_data_message(variable);               \
    }                                                                                            \
    GTEST_SKIP() << ::urbanray::test_data::missing_third_party_data_message(variable);           \
  }                                                                                              \
  static_assert(true, "a semicolon after the macro")
