// Material detail end to end (issue 5): the thesis' Figure 3.15 case, a tall building whose
// windows reflect all shortwave (albedo 1.0, all specular) beside a short one, run with and
// without --material-detail; and the promise that with detail off a typed building is exactly
// the uniform-material model.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.h"

namespace {

using namespace urbanray::cli_test;

const std::string kFig315 = URBANRAY_TEST_DATA_DIR "/material_detail/fig315.xml";
const std::string kFig315Uniform = URBANRAY_TEST_DATA_DIR "/material_detail/fig315_uniform.xml";
// tests/data holds building_types/Fig315Tower: a user's type folder on the search path.
const std::string kResources = " --resources " URBANRAY_TEST_DATA_DIR;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

// A CSV file as its header's column index and its rows.
struct Csv {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<std::string>> rows;
  double number(std::size_t row, const std::string& name) const {
    return std::stod(rows[row][column.at(name)]);
  }
  const std::string& text(std::size_t row, const std::string& name) const {
    return rows[row][column.at(name)];
  }
};

Csv read_csv(const fs::path& path) {
  Csv csv;
  const auto lines = lines_of(read_file(path));
  if (lines.empty()) return csv;
  const auto header = split(lines[0]);
  for (std::size_t i = 0; i < header.size(); ++i) csv.column[header[i]] = i;
  for (std::size_t i = 1; i < lines.size(); ++i) csv.rows.push_back(split(lines[i]));
  return csv;
}

// One run's results, by element.
struct RunResult {
  Csv patches, element_table, series;
};

class MaterialDetail : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("urbanray_detail_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunResult run(const std::string& scene, const std::string& name, const std::string& options) {
    const fs::path out = dir_ / name;
    const Result result =
        run_urbanray(kResources + " run " + scene + " --out " + out.string() + options);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return {read_csv(out / "patches.csv"), read_csv(out / "element_table.csv"),
            read_csv(out / "elements.csv")};
  }
  fs::path dir_;
};

// Patch centroid of each patch id.
struct Centroid {
  double x, y, z, ny;
};
std::map<int, Centroid> centroids(const Csv& patches) {
  std::map<int, Centroid> result;
  for (std::size_t r = 0; r < patches.rows.size(); ++r) {
    result[std::stoi(patches.text(r, "patch_id"))] = {
        patches.number(r, "cx_m"), patches.number(r, "cy_m"), patches.number(r, "cz_m"),
        patches.number(r, "ny")};
  }
  return result;
}

bool daytime(const std::string& time) {
  const int hour = std::stoi(time.substr(11, 2));
  return hour >= 9 && hour <= 17;
}

TEST_F(MaterialDetail, Fig315WindowsAreCoolerAndLightTheGroundInFrontOfThem) {
  const RunResult off = run(kFig315, "off", "");
  const RunResult on = run(kFig315, "on", " --material-detail");
  const auto patch_at = centroids(on.patches);

  // Detail splits the tower's walls: its element table names ideal_reflector elements.
  std::map<int, std::string> material_on;
  for (std::size_t r = 0; r < on.element_table.rows.size(); ++r) {
    material_on[std::stoi(on.element_table.text(r, "element"))] =
        on.element_table.text(r, "material");
  }
  const auto glass_count = std::count_if(material_on.begin(), material_on.end(), [](const auto& e) {
    return e.second == "ideal_reflector";
  });
  EXPECT_GT(glass_count, 20);
  EXPECT_GT(on.element_table.rows.size(), off.element_table.rows.size());

  // (1) On the tower's south wall (y = 0, facing -y, x in [0, 10]), window elements are cooler
  // than the brick around them over the day's sunny hours: they absorb no shortwave.
  double glass_T = 0.0, brick_T = 0.0;
  int glass_n = 0, brick_n = 0;
  for (std::size_t r = 0; r < on.series.rows.size(); ++r) {
    if (!daytime(on.series.text(r, "time"))) continue;
    const int element = std::stoi(on.series.text(r, "element"));
    const Centroid c = patch_at.at(std::stoi(on.series.text(r, "patch")));
    if (!(c.ny < -0.99 && std::abs(c.y) < 1e-6 && c.x > 0 && c.x < 10)) continue;
    const double t = on.series.number(r, "surface_temperature_K");
    if (material_on[element] == "ideal_reflector") {
      glass_T += t;
      ++glass_n;
    } else if (material_on[element] == "red_brick") {
      brick_T += t;
      ++brick_n;
    }
  }
  ASSERT_GT(glass_n, 0);
  ASSERT_GT(brick_n, 0);
  EXPECT_LT(glass_T / glass_n + 2.0, brick_T / brick_n)
      << "glass " << glass_T / glass_n << " K, brick " << brick_T / brick_n << " K";

  // (2) The ground in front of the south wall (x in [0, 10], y in [-30, 0]) receives more
  // reflected shortwave with detail on: the windows mirror the sun onto it.
  const auto ground_reflected = [&](const RunResult& result) {
    const auto at = centroids(result.patches);
    double sum = 0.0;
    for (std::size_t r = 0; r < result.series.rows.size(); ++r) {
      if (result.series.text(r, "surface_kind") != "ground") continue;
      const Centroid c = at.at(std::stoi(result.series.text(r, "patch")));
      if (c.x > 0 && c.x < 10 && c.y > -30 && c.y < 0) {
        sum += result.series.number(r, "reflected_shortwave_W_m2");
      }
    }
    return sum;
  };
  const double reflected_off = ground_reflected(off);
  const double reflected_on = ground_reflected(on);
  EXPECT_GT(reflected_on, 1.5 * reflected_off)
      << "on " << reflected_on << ", off " << reflected_off;
  // The mirrored beam is what the glass sends on; brick mirrors nothing.
  double mirrored_off = 0.0;
  for (std::size_t r = 0; r < off.series.rows.size(); ++r) {
    mirrored_off += off.series.number(r, "mirrored_shortwave_W_m2");
  }
  EXPECT_EQ(mirrored_off, 0.0);
}

TEST_F(MaterialDetail, DetailOffIsExactlyTheUniformMaterialModel) {
  // fig315_uniform.xml is fig315.xml with the tower's type replaced by its base and roof
  // materials written out: with detail off both must give the same files, byte for byte.
  const fs::path a = dir_ / "typed";
  const fs::path b = dir_ / "uniform";
  const std::string quick = " --sample-grid 2 --rays-per-point 16 --sensor-rays 64";
  ASSERT_EQ(run_urbanray(kResources + " run " + kFig315 + " --out " + a.string() + quick).exit_code,
            0);
  ASSERT_EQ(run_urbanray(kResources + " run " + kFig315Uniform + " --out " + b.string() + quick)
                .exit_code,
            0);
  for (const char* file : {"elements.csv", "element_table.csv", "patches.csv"}) {
    EXPECT_EQ(read_file(a / file), read_file(b / file)) << file;
  }
}

TEST_F(MaterialDetail, TheScenesSettingTurnsDetailOnAndTheCommandLineOverridesIt) {
  // fig315.xml with <settings material_detail="true">: without a flag the run has detail
  // (more elements than patches); --no-material-detail turns it off again.
  std::string text = read_file(kFig315);
  const std::string settings = "<settings patch_size_m=\"2.0\" seed=\"3\"";
  ASSERT_NE(text.find(settings), std::string::npos);
  text.replace(text.find(settings), settings.size(), settings + " material_detail=\"true\"");
  const fs::path scene = dir_ / "fig315_detail.xml";
  std::ofstream(scene) << text;
  const std::string quick = " --sample-grid 1 --rays-per-point 4 --sensor-rays 16";
  const RunResult by_setting = run(scene.string(), "setting", quick);
  const RunResult overridden = run(scene.string(), "overridden", quick + " --no-material-detail");
  EXPECT_GT(by_setting.element_table.rows.size(), by_setting.patches.rows.size());
  EXPECT_EQ(overridden.element_table.rows.size(), overridden.patches.rows.size());
}

}  // namespace
