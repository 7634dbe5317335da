#include "scene_test_support.h"

#include <unistd.h>

#include <fstream>

#include "core/input_error.h"
#include "scene/scene_loader.h"

namespace urbanray::scene::testing {

TempDir::TempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = std::string(info->test_suite_name()) + "." + info->name();
  path_ = std::filesystem::temp_directory_path() /
          ("urbanray-scene-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::filesystem::path TempDir::write(const std::string& name, const std::string& text) const {
  const std::filesystem::path file = path_ / name;
  std::ofstream out(file, std::ios::binary);
  out << text;
  return file;
}

std::string scene_with(const std::string& body) {
  return "<scene version=\"1\" name=\"t\">\n" + body + "</scene>\n";
}

::testing::AssertionResult throws_input_error(const std::function<void()>& action,
                                              const std::string& path, int line, int column,
                                              const std::string& message) {
  std::string expected = path;
  if (line > 0) expected += ":" + std::to_string(line);
  if (line > 0 && column > 0) expected += ":" + std::to_string(column);
  expected += ": " + message;
  try {
    action();
  } catch (const InputError& error) {
    if (error.what() != expected) {
      return ::testing::AssertionFailure()
             << "\n  expected: " << expected << "\n    actual: " << error.what();
    }
    if (error.location().path != path || error.location().line != line ||
        error.location().column != column) {
      return ::testing::AssertionFailure() << "location() is " << error.location().to_string();
    }
    return ::testing::AssertionSuccess();
  } catch (const std::exception& error) {
    return ::testing::AssertionFailure() << "threw a non-input error: " << error.what();
  }
  return ::testing::AssertionFailure() << "did not throw; expected " << expected;
}

::testing::AssertionResult scene_fails(const std::string& xml, int line, int column,
                                       const std::string& message) {
  const TempDir dir;
  const std::filesystem::path file = dir.write("s.xml", xml);
  return throws_input_error([&] { load_scene(file); }, file.string(), line, column, message);
}

}  // namespace urbanray::scene::testing
