#include "output/sensor_table.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace urbanray::output {
namespace {

constexpr const char* kHeader =
    "time,sensor,Kdown_W_m2,Kup_W_m2,Kn_W_m2,Ke_W_m2,Ks_W_m2,Kw_W_m2,"
    "Ldown_W_m2,Lup_W_m2,Ln_W_m2,Le_W_m2,Ls_W_m2,Lw_W_m2,shortwave_W_m2,longwave_W_m2\n";

TEST(SensorTable, HeaderOnlyWithoutRows) { EXPECT_EQ(sensor_table_csv({}), kHeader); }

TEST(SensorTable, SixDirectionalFillsKAndLPlaneFillsTheLastTwo) {
  SensorRow station;
  station.time_iso = "2003-07-30T12:30:00+01:00";
  station.sensor = "station";
  station.six_directional = true;
  station.shortwave_W_m2 = {800.0, 120.5, 90.0, 150.0, 300.25, 60.0};
  station.longwave_W_m2 = {350.0, 450.0, 400.0, 401.0, 402.0, 403.0};
  station.plane_shortwave_W_m2 = 999.0;  // not a plane sensor: not written
  SensorRow wall;
  wall.time_iso = station.time_iso;
  wall.sensor = "wall";
  wall.six_directional = false;
  wall.shortwave_W_m2 = {1, 2, 3, 4, 5, 6};  // not six-directional: not written
  wall.plane_shortwave_W_m2 = 212.5;
  wall.plane_longwave_W_m2 = 0.0;
  const std::vector<SensorRow> rows = {station, wall};
  EXPECT_EQ(sensor_table_csv(rows),
            std::string(kHeader) +
                "2003-07-30T12:30:00+01:00,station,800,120.5,90,150,300.25,60,"
                "350,450,400,401,402,403,,\n"
                "2003-07-30T12:30:00+01:00,wall,,,,,,,,,,,,,212.5,0\n");
}

TEST(SensorTable, OneRowPerSensorAndStepWithSixteenFieldsEach) {
  std::vector<SensorRow> rows;
  for (int step = 0; step < 3; ++step) {
    for (int sensor = 0; sensor < 2; ++sensor) {
      SensorRow row;
      row.time_iso = "2003-07-30T0" + std::to_string(step) + ":30:00+01:00";
      row.sensor = "s" + std::to_string(sensor);
      row.six_directional = sensor == 0;
      rows.push_back(row);
    }
  }
  const std::string csv = sensor_table_csv(rows);
  std::size_t lines = 0;
  std::size_t start = 0;
  while (start < csv.size()) {
    const std::size_t end = csv.find('\n', start);
    ASSERT_NE(end, std::string::npos);
    const std::string line = csv.substr(start, end - start);
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 15) << line;
    ++lines;
    start = end + 1;
  }
  EXPECT_EQ(lines, 1 + rows.size());
}

TEST(SensorTable, NamesThatNeedItAreQuoted) {
  SensorRow row;
  row.time_iso = "T";
  row.sensor = "roof, \"north\"";
  row.plane_shortwave_W_m2 = 1.0;
  row.plane_longwave_W_m2 = 2.0;
  const std::vector<SensorRow> rows = {row};
  EXPECT_EQ(sensor_table_csv(rows),
            std::string(kHeader) + "T,\"roof, \"\"north\"\"\",,,,,,,,,,,,,1,2\n");
}

}  // namespace
}  // namespace urbanray::output
