// Helpers for scene tests: a private temporary folder per test, and assertions on the exact
// text and location of InputErrors.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

namespace urbanray::scene::testing {

// A fresh folder under the system temporary folder, named after the running test, removed
// again at the end of the test.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Writes `text` to path()/name and returns that path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// "<scene version=\"1\" name=\"t\">\n" + body + "</scene>\n": body's first line is line 2.
std::string scene_with(const std::string& body);

// Runs `action`, which must throw urbanray::InputError whose what() is exactly
// "<path>:<line>:<column>: <message>" (without the column when it is 0, without line and
// column when the line is 0) and whose
// location() says the same.
::testing::AssertionResult throws_input_error(const std::function<void()>& action,
                                              const std::string& path, int line, int column,
                                              const std::string& message);

// Writes `xml` to s.xml in a fresh folder, loads it, and expects the error at s.xml:line:col.
::testing::AssertionResult scene_fails(const std::string& xml, int line, int column,
                                       const std::string& message);

}  // namespace urbanray::scene::testing
