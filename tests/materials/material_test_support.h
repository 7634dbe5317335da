// Assertions for material-database tests: the exact text and location of an InputError.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/input_error.h"

namespace urbanray::materials::testing {

inline const std::string kMaterialDataDir = URBANRAY_TEST_DATA_DIR "/materials";

// `action` must throw InputError whose location() is path:line:column and whose message()
// is exactly `message` (and what() the two joined by ": ").
inline ::testing::AssertionResult throws_input_error(const std::function<void()>& action,
                                                     const std::string& path, int line, int column,
                                                     const std::string& message) {
  try {
    action();
  } catch (const InputError& error) {
    const FileLocation expected_where{path, line, column};
    const std::string expected = expected_where.to_string() + ": " + message;
    if (error.what() != expected) {
      return ::testing::AssertionFailure()
             << "\n  expected: " << expected << "\n  actual:   " << error.what();
    }
    if (error.location().path != path || error.location().line != line ||
        error.location().column != column || error.message() != message) {
      return ::testing::AssertionFailure() << "location() or message() differ from what()";
    }
    return ::testing::AssertionSuccess();
  } catch (const std::exception& error) {
    return ::testing::AssertionFailure() << "threw something else: " << error.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace urbanray::materials::testing
