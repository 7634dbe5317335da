#include "output/element_series.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "output/output_test_meshes.h"

namespace urbanray::output {
namespace {

// Five columns of the kinds a run writes (the run's own come from pipeline/field_registry.h).
std::vector<ElementSeriesColumn> test_columns() {
  return {{"surface_temperature", "K"},
          {"absorbed_shortwave", "W/m2"},
          {"incoming_longwave", "W/m2"},
          {"sensible_heat", "W/m2"},
          {"sunlit_fraction", ""}};
}

constexpr const char* kStandardHeader =
    "time,element,patch,surface_kind,surface_temperature_K,absorbed_shortwave_W_m2,"
    "incoming_longwave_W_m2,sensible_heat_W_m2,sunlit_fraction\n";

// The five standard fields of a step, each element e given base + e + column / 8 (exact in
// binary floating point).
struct StepFields {
  std::vector<std::vector<double>> values;
  std::vector<ElementFieldView> views;
};
StepFields standard_fields(double base) {
  StepFields step;
  // Static: the views name these strings.
  static const std::vector<ElementSeriesColumn> columns = test_columns();
  step.values.resize(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    for (std::size_t e = 0; e < 3; ++e) {
      step.values[c].push_back(base + static_cast<double>(e) + static_cast<double>(c) / 8.0);
    }
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    step.views.push_back({columns[c].name, columns[c].unit, step.values[c]});
  }
  return step;
}

// Expects `action` to throw an InputError whose full text (location and message) is `what`.
void expect_input_error(const std::function<void()>& action, const std::string& what) {
  try {
    action();
    ADD_FAILURE() << "no InputError; expected " << what;
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), what);
  }
}

TEST(ElementSeries, StandardHeaderExact) {
  const ElementSeriesWriter writer(testing::two_patch_mesh(), testing::two_patch_elements(),
                                   test_columns());
  EXPECT_EQ(writer.text(), kStandardHeader);
  EXPECT_EQ(writer.header(), kStandardHeader);
  EXPECT_EQ(writer.step_count(), 0u);
}

TEST(ElementSeries, OneRowPerElementAndStepExact) {
  ElementSeriesWriter writer(testing::two_patch_mesh(), testing::two_patch_elements(),
                             {{"surface_temperature", "K"}, {"sunlit_fraction", ""}});
  const std::vector<double> t1 = {290.5, 291.0, 300.0};
  const std::vector<double> s1 = {1.0, 0.0, 0.25};
  const std::vector<double> t2 = {-0.0, 1e-7, 123456789.125};
  const std::vector<double> s2 = {0.1, 0.2, 0.3};
  writer.append_step(
      "2003-07-30T01:30:00+01:00",
      std::vector<ElementFieldView>{{"surface_temperature", "K", t1}, {"sunlit_fraction", "", s1}});
  writer.append_step(
      "2003-07-30T02:30:00+01:00",
      std::vector<ElementFieldView>{{"surface_temperature", "K", t2}, {"sunlit_fraction", "", s2}});
  EXPECT_EQ(writer.step_count(), 2u);
  EXPECT_EQ(writer.text(),
            "time,element,patch,surface_kind,surface_temperature_K,sunlit_fraction\n"
            "2003-07-30T01:30:00+01:00,0,0,wall,290.5,1\n"
            "2003-07-30T01:30:00+01:00,1,0,wall,291,0\n"
            "2003-07-30T01:30:00+01:00,2,1,roof,300,0.25\n"
            "2003-07-30T02:30:00+01:00,0,0,wall,0,0.1\n"
            "2003-07-30T02:30:00+01:00,1,0,wall,1e-07,0.2\n"
            "2003-07-30T02:30:00+01:00,2,1,roof,123456789.125,0.3\n");
}

TEST(ElementSeries, TakeTextStreamsTheSameFile) {
  ElementSeriesWriter whole(testing::two_patch_mesh(), testing::two_patch_elements(),
                            test_columns());
  ElementSeriesWriter streamed(testing::two_patch_mesh(), testing::two_patch_elements(),
                               test_columns());
  std::string concatenated;
  for (int step = 0; step < 3; ++step) {
    const StepFields fields = standard_fields(100.0 * step);
    const std::string time = "2003-07-30T0" + std::to_string(step) + ":30:00+01:00";
    whole.append_step(time, fields.views);
    streamed.append_step(time, fields.views);
    concatenated += streamed.take_text();
  }
  EXPECT_EQ(concatenated, whole.text());
  EXPECT_EQ(streamed.text(), "");
  EXPECT_EQ(streamed.step_count(), 3u);
}

TEST(ElementSeries, ReadsBackEveryColumn) {
  ElementSeriesWriter writer(testing::two_patch_mesh(), testing::two_patch_elements(),
                             test_columns());
  const StepFields first = standard_fields(0.1);
  const StepFields second = standard_fields(1.0 / 3.0);
  writer.append_step("2003-07-30T00:30:00+01:00", first.views);
  writer.append_step("2003-07-30T01:30:00+01:00", second.views);

  const auto path = std::filesystem::temp_directory_path() / "urbanray_element_series_test.csv";
  {
    std::ofstream file(path, std::ios::binary);
    file << writer.text();
  }
  const ElementSeriesTable table = read_element_series(path);
  std::filesystem::remove(path);

  EXPECT_EQ(table.value_columns,
            (std::vector<std::string>{"surface_temperature_K", "absorbed_shortwave_W_m2",
                                      "incoming_longwave_W_m2", "sensible_heat_W_m2",
                                      "sunlit_fraction"}));
  ASSERT_EQ(table.row_count(), 6u);
  EXPECT_EQ(table.element, (std::vector<std::uint32_t>{0, 1, 2, 0, 1, 2}));
  EXPECT_EQ(table.patch, (std::vector<std::uint32_t>{0, 0, 1, 0, 0, 1}));
  using mesh::SurfaceKind;
  EXPECT_EQ(table.surface_kind,
            (std::vector<SurfaceKind>{SurfaceKind::wall, SurfaceKind::wall, SurfaceKind::roof,
                                      SurfaceKind::wall, SurfaceKind::wall, SurfaceKind::roof}));
  EXPECT_EQ(table.time[2], "2003-07-30T00:30:00+01:00");
  EXPECT_EQ(table.time[3], "2003-07-30T01:30:00+01:00");
  ASSERT_EQ(table.values.size(), 5u);
  for (std::size_t c = 0; c < 5; ++c) {
    for (std::size_t e = 0; e < 3; ++e) {
      // Shortest round-trip text: the very doubles written come back.
      EXPECT_EQ(table.values[c][e], first.values[c][e]);
      EXPECT_EQ(table.values[c][3 + e], second.values[c][e]);
    }
  }
  EXPECT_EQ(table.find_column("sensible_heat_W_m2"), 3u);
  EXPECT_EQ(table.find_column("sensible_heat"), std::nullopt);
}

TEST(ElementSeries, ReaderAcceptsCrlfAndNoFinalLineEnd) {
  const ElementSeriesTable table = parse_element_series(
      "time,element,patch,surface_kind,x_K\r\nT,4,2,free,1.5\r\nT,5,2,ground,-2", "e.csv");
  EXPECT_EQ(table.value_columns, (std::vector<std::string>{"x_K"}));
  EXPECT_EQ(table.element, (std::vector<std::uint32_t>{4, 5}));
  EXPECT_EQ(table.surface_kind,
            (std::vector<mesh::SurfaceKind>{mesh::SurfaceKind::free, mesh::SurfaceKind::ground}));
  EXPECT_EQ(table.values[0], (std::vector<double>{1.5, -2.0}));
}

TEST(ElementSeries, ReaderErrorsNameFileLineColumn) {
  const std::string header = "time,element,patch,surface_kind,x_K\n";
  expect_input_error([] { parse_element_series("", "e.csv"); },
                     "e.csv:1:1: element series: empty file; expected the header "
                     "time,element,patch,surface_kind,...");
  expect_input_error([] { parse_element_series("time,element,patches,surface_kind\n", "e.csv"); },
                     "e.csv:1:1: element series header: expected it to start with "
                     "time,element,patch,surface_kind, got \"time,element,patches,surface_kind\"");
  expect_input_error([&] { parse_element_series(header + "T,0,0,wall\n", "e.csv"); },
                     "e.csv:2:1: element series row: expected 5 fields (as in the header), got 4");
  expect_input_error([&] { parse_element_series(header + "T,0,-1,wall,1\n", "e.csv"); },
                     "e.csv:2:5: patch: expected a non-negative integer id, got \"-1\"");
  expect_input_error([&] { parse_element_series(header + "T,0,0,Wall,1\n", "e.csv"); },
                     "e.csv:2:7: surface_kind: unknown \"Wall\"; known: wall, roof, ground, free");
  expect_input_error(
      [&] { parse_element_series(header + "T,0,0,wall,1\nT,1,0,roof,nan\n", "e.csv"); },
      "e.csv:3:12: x_K: expected a finite number, got \"nan\"");
  expect_input_error(
      [] { read_element_series("/nonexistent/urbanray/elements.csv"); },
      "/nonexistent/urbanray/elements.csv: cannot read the element series file: no such "
      "file or no permission");
}

TEST(ElementSeriesDeathTest, FieldsOutOfOrderAreABug) {
  ElementSeriesWriter writer(testing::two_patch_mesh(), testing::two_patch_elements(),
                             {{"surface_temperature", "K"}, {"sunlit_fraction", ""}});
  const std::vector<double> values = {1.0, 2.0, 3.0};
  const std::vector<ElementFieldView> swapped = {{"sunlit_fraction", "", values},
                                                 {"surface_temperature", "K", values}};
  EXPECT_DEATH(writer.append_step("T", swapped), "a step gives the series' columns in their order");
}

}  // namespace
}  // namespace urbanray::output
