// The resource search path (core/resource_path.h): its order, and the standard material
// database read along it. The path is fixed once per process, so this is its own test
// program; ctest runs each test in a process of its own.
#include "core/resource_path.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "materials/material_database.h"

namespace urbanray {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceResources = URBANRAY_SOURCE_RESOURCE_DIR;

// A fresh folder for this process, removed at the end of the test.
class TempDir {
 public:
  TempDir()
      : path_(fs::temp_directory_path() /
              ("urbanray_resource_path_test_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Sets (or, with nullptr, unsets) an environment variable for the scope.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnvironment() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(ResourcePath, AddedThenEnvironmentThenShipped) {
  const std::vector<fs::path> added = {"/opt/a", "/opt/b"};
  EXPECT_EQ(compose_resource_search_path(added, "/env/c:/env/d", "/usr/share/urbanray"),
            (std::vector<fs::path>{"/opt/a", "/opt/b", "/env/c", "/env/d", "/usr/share/urbanray"}));
  // Empty entries are skipped; no environment variable means no entries.
  EXPECT_EQ(compose_resource_search_path({}, ":/env/c::/env/d:", "/s"),
            (std::vector<fs::path>{"/env/c", "/env/d", "/s"}));
  EXPECT_EQ(compose_resource_search_path({}, "", "/s"), (std::vector<fs::path>{"/s"}));
}

TEST(ResourcePath, EntriesAreAbsoluteAndListedOnce) {
  EXPECT_EQ(compose_resource_search_path({}, "rel/dir", "/s"),
            (std::vector<fs::path>{fs::current_path() / "rel/dir", "/s"}));
  // The same directory, spelt differently, is kept where it first appears (without a
  // trailing separator).
  const std::vector<fs::path> added = {"/opt/a/"};
  EXPECT_EQ(compose_resource_search_path(added, "/s:/opt/x/../a", "/s/"),
            (std::vector<fs::path>{"/opt/a", "/s"}));
}

TEST(ResourcePath, ShippedDirectory) {
  {
    const ScopedEnvironment dir(kResourceDirVariable, "/somewhere/resources");
    EXPECT_EQ(shipped_resource_directory(), fs::path("/somewhere/resources"));
  }
  {
    // Unset, and the test program has no ../share/urbanray beside it: the source tree's.
    const ScopedEnvironment dir(kResourceDirVariable, nullptr);
    EXPECT_EQ(shipped_resource_directory(), kSourceResources);
  }
}

TEST(ResourcePath, StandardDatabaseReadsEveryMaterialsFileOnThePath) {
  const TempDir temp;
  const fs::path added = temp.path() / "added";
  const fs::path from_environment = temp.path() / "environment";
  const fs::path without_file = temp.path() / "no_materials";
  for (const auto& dir : {added, from_environment, without_file}) fs::create_directories(dir);
  std::ofstream(added / "materials.xml")
      << "<materials version=\"1\">\n"
         "  <material name=\"terracotta\" albedo=\"0.33\" emissivity=\"0.9\" source=\"test\">\n"
         "    <layer thickness_m=\"0.02\" conductivity_W_mK=\"1\" density_kg_m3=\"2000\"\n"
         "           specific_heat_J_kgK=\"800\" source=\"test\"/>\n"
         "  </material>\n"
         "</materials>\n";
  std::ofstream(from_environment / "materials.xml")
      << "<materials version=\"1\">\n"
         "  <material name=\"basalt\" albedo=\"0.1\" emissivity=\"0.95\" source=\"test\">\n"
         "    <layer thickness_m=\"0.3\" conductivity_W_mK=\"3.5\" density_kg_m3=\"2900\"\n"
         "           specific_heat_J_kgK=\"1000\" source=\"test\"/>\n"
         "  </material>\n"
         "</materials>\n";
  const std::string environment_path = from_environment.string() + ":" + without_file.string();
  const ScopedEnvironment path_variable(kResourcePathVariable, environment_path.c_str());
  const ScopedEnvironment dir_variable(kResourceDirVariable, nullptr);

  add_resource_directory(added);
  EXPECT_EQ(resource_search_path(),
            (std::vector<fs::path>{added, from_environment, without_file, kSourceResources}));
  EXPECT_EQ(materials::MaterialDatabase::standard_files(),
            (std::vector<fs::path>{added / "materials.xml", from_environment / "materials.xml",
                                   kSourceResources / "materials.xml"}));

  const materials::MaterialDatabase& standard = materials::MaterialDatabase::standard();
  const materials::MaterialDatabase shipped =
      materials::MaterialDatabase::read({kSourceResources / "materials.xml"});
  EXPECT_EQ(standard.size(), shipped.size() + 2);
  ASSERT_TRUE(standard.find("terracotta").has_value());
  EXPECT_EQ(standard.material(*standard.find("terracotta")).albedo, 0.33);
  EXPECT_EQ(standard.material(*standard.find("terracotta")).where.path,
            (added / "materials.xml").string());
  ASSERT_TRUE(standard.find("basalt").has_value());
  EXPECT_TRUE(standard.find("red_brick").has_value());
  // Fixed once read: the environment no longer matters.
  const ScopedEnvironment later(kResourcePathVariable, "/elsewhere");
  EXPECT_EQ(resource_search_path().size(), 4u);
}

TEST(ResourcePathDeathTest, AddingADirectoryAfterThePathWasReadIsABug) {
  // All inside the death test's child process, so this process's path stays unread.
  EXPECT_DEATH(
      {
        (void)resource_search_path();
        add_resource_directory("/too/late");
      },
      "invariant violated.*before the resource search path is first read");
}

}  // namespace
}  // namespace urbanray
