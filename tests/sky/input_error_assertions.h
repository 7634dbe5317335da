// Assertions on the InputErrors of the weather readers and the forcing.
#pragma once

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace urbanray::sky::testing {

// Runs `action` expecting an InputError at line:column whose message contains `text`.
inline ::testing::AssertionResult fails_with(const std::function<void()>& action, int line,
                                             int column, const std::string& text) {
  try {
    action();
  } catch (const InputError& error) {
    if (error.location().line != line || error.location().column != column ||
        error.message().find(text) == std::string::npos) {
      return ::testing::AssertionFailure()
             << "got " << error.what() << " (line " << error.location().line << ", column "
             << error.location().column << "); expected " << line << ":" << column << " '" << text
             << "'";
    }
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no InputError thrown; expected '" << text << "'";
}

}  // namespace urbanray::sky::testing
