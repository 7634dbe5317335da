#include "apps/urbanray/run_outputs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/physical_constants.h"
#include "core/version.h"
#include "materials/building_type_registry.h"
#include "output/element_series.h"
#include "output/element_table.h"
#include "output/sensor_table.h"
#include "output/viewfactor_tables.h"
#include "output/vtk_polydata.h"
#include "sky/local_time.h"

namespace urbanray::cli {
namespace {

std::string step_time_iso(const RunPipeline& pipeline, std::size_t step) {
  return sky::format_iso(pipeline.simulation().forcing()[step].time);
}

std::vector<output::ElementFieldView> recorded_fields(const FieldRecorder& recorder,
                                                      std::size_t r) {
  std::vector<output::ElementFieldView> fields;
  for (std::size_t c = 0; c < recorder.columns().size(); ++c) {
    fields.push_back(
        {recorder.columns()[c].name, recorder.columns()[c].unit, recorder.values(r, c)});
  }
  return fields;
}

std::string sensors_csv(const RunPipeline& pipeline) {
  const radiation::SensorModel& sensors = pipeline.sensor_model();
  std::vector<output::SensorRow> rows;
  rows.reserve(sensors.readings().size());
  for (const radiation::SensorReading& reading : sensors.readings()) {
    const radiation::SensorPoint& sensor = sensors.sensors()[reading.sensor];
    rows.push_back({step_time_iso(pipeline, reading.step), sensor.name, sensor.six_directional,
                    reading.shortwave_W_m2, reading.longwave_W_m2, reading.plane_shortwave_W_m2,
                    reading.plane_longwave_W_m2});
  }
  return output::sensor_table_csv(rows);
}

}  // namespace

std::string run_summary_json(const RunPipeline& pipeline, const RunTiming& timing) {
  const simulation::Simulation& sim = pipeline.simulation();
  const viewfactor::ViewFactors& vf = pipeline.view_factor_model().view_factors();
  const std::size_t elements = pipeline.elements().elements.size();

  double max_svf_stderr = 0.0, sum_svf_stderr = 0.0, max_factor_stderr = 0.0;
  double max_beyond = 0.0;
  for (std::size_t e = 0; e < elements; ++e) {
    max_svf_stderr = std::max(max_svf_stderr, vf.sky.sky_view_stderr[e]);
    sum_svf_stderr += vf.sky.sky_view_stderr[e];
    max_beyond = std::max(max_beyond, vf.sky.beyond_domain_fraction[e]);
  }
  for (const double se : vf.factors.factor_stderr)
    max_factor_stderr = std::max(max_factor_stderr, se);
  double max_sensor_stderr = 0.0;
  for (const viewfactor::PointView& view : pipeline.sensor_model().views()) {
    max_sensor_stderr = std::max(max_sensor_stderr, view.sky_view_stderr);
  }

  nlohmann::ordered_json json;
  json["urbanray_version"] = kVersion;
  json["scene"] = pipeline.scene().name;
  json["ray_tracer"] = std::string(pipeline.tracer().backend_name());
  json["counts"] = {
      {"buildings", pipeline.scene().buildings.size()},
      {"patches", pipeline.mesh().patches.size()},
      {"elements", elements},
      {"material_detail", pipeline.options().material_detail},
      {"sample_points", vf.samples.points.size()},
      {"element_factor_entries", vf.factors.entry_count()},
      {"sensors", pipeline.scene().sensors.size()},
      {"steps", sim.forcing().size() - sim.spin_up_steps()},
      {"spin_up_steps", sim.spin_up_steps()},
      {"step_s", sim.step_s()},
  };
  const std::uint64_t sensor_rays = pipeline.sensor_model().rays_traced();
  json["rays_traced"] = {
      {"view_factors", vf.rays_traced},
      {"sun_shadow", pipeline.view_factor_model().shadow_rays_traced()},
      {"sun_mirror", pipeline.view_factor_model().mirror_rays_traced()},
      {"sensors", sensor_rays},
      {"total", vf.rays_traced + pipeline.view_factor_model().shadow_rays_traced() +
                    pipeline.view_factor_model().mirror_rays_traced() + sensor_rays},
  };
  nlohmann::ordered_json times = nlohmann::ordered_json::object();
  for (const auto& model : sim.model_times()) times[model.name] = model.seconds;
  json["time_s"] = {{"setup", timing.setup_s}, {"run", timing.run_s}, {"models", times}};
  json["max_energy_residual_W_m2"] = pipeline.energy_model().max_residual_W_m2();
  json["monte_carlo"] = {
      {"sample_grid_n", pipeline.view_factor_model().settings().sample_grid_n},
      {"rays_per_point", pipeline.view_factor_model().settings().rays_per_point},
      {"max_sky_view_factor_stderr", max_svf_stderr},
      {"mean_sky_view_factor_stderr",
       elements ? sum_svf_stderr / static_cast<double>(elements) : 0.0},
      {"max_element_factor_stderr", max_factor_stderr},
      {"max_beyond_domain_fraction", max_beyond},
      {"sensor_rays_per_plane", pipeline.options().physics.sensor_rays},
      {"max_sensor_sky_view_factor_stderr", max_sensor_stderr},
  };
  json["radiation"] = {
      {"sky_model", to_string(pipeline.options().physics.sky)},
      {"shortwave_max_iterations", pipeline.shortwave_model().max_iterations()},
      {"shortwave_unconverged_steps", pipeline.shortwave_model().unconverged_steps()},
      {"longwave_max_iterations", pipeline.longwave_model().max_iterations()},
      {"longwave_unconverged_steps", pipeline.longwave_model().unconverged_steps()},
  };
  json["energy"] = {
      {"indoor_temperature_C", pipeline.options().physics.indoor_temperature_C},
      {"deep_soil_temperature_C",
       pipeline.energy_model().deep_soil_temperature_K() - kZeroCelsius_K},
      {"conduction_bytes_per_element",
       elements ? pipeline.energy_model().solver_bytes() / elements : 0},
  };
  // Building types: how many buildings have one, and how a <cityConfiguration> drew them.
  const scene::Scene& scene = pipeline.scene();
  const auto typed =
      std::count_if(scene.buildings.begin(), scene.buildings.end(),
                    [](const scene::Building& b) { return b.building_type.has_value(); });
  json["building_types"] = {{"typed_buildings", typed}};
  if (scene.city && scene.building_types != nullptr) {
    nlohmann::ordered_json types = nlohmann::ordered_json::array();
    for (const scene::CityTypeCount& type : scene.city->types) {
      types.push_back({{"type", scene.building_types->type(type.type).name},
                       {"percent", type.percent},
                       {"buildings", type.buildings}});
    }
    json["building_types"]["city_seed"] = scene.city->seed;
    json["building_types"]["city_genres"] = types;
    json["building_types"]["explicitly_typed"] = scene.city->explicitly_typed;
    json["building_types"]["without_eligible_genre"] = scene.city->without_eligible_type;
  }
  json["warnings"] = pipeline.warnings();
  return json.dump(2) + "\n";
}

std::vector<std::string> write_run_outputs(const RunPipeline& pipeline, const RunTiming& timing,
                                           const std::filesystem::path& out) {
  std::vector<std::string> written;
  const auto write = [&](const std::string& relative, const std::string& text) {
    write_file_atomically(out / relative, text);
    written.push_back(relative);
  };
  const mesh::Mesh& mesh = pipeline.mesh();
  const mesh::ElementTable& elements = pipeline.elements();
  const FieldRecorder& recorder = pipeline.recorder();

  write("patches.csv", output::viewfactor_patch_table_csv(
                           mesh, elements, pipeline.view_factor_model().view_factors()));
  write("sensors.csv", sensors_csv(pipeline));
  write("element_table.csv", output::element_table_csv(mesh, elements));

  std::vector<output::ElementSeriesColumn> columns;
  for (const FieldRecorder::Column& column : recorder.columns()) {
    columns.push_back({column.name, column.unit});
  }
  output::ElementSeriesWriter series(mesh, elements, columns);
  const output::VtkPolyDataWriter vtk(mesh, elements);
  std::vector<output::PvdEntry> collection;
  std::filesystem::create_directories(out / "paraview" / "steps");
  for (std::size_t r = 0; r < recorder.recorded_steps(); ++r) {
    const std::size_t step = recorder.step_index(r);
    const std::vector<output::ElementFieldView> fields = recorded_fields(recorder, r);
    series.append_step(step_time_iso(pipeline, step), fields);
    const std::string file = output::vtk_step_file_name(r);
    write_file_atomically(out / "paraview" / file, vtk.xml(fields));
    // Seconds since the period's start: steps are equal, so exactly (step - spin-up) * dt.
    const std::size_t period_step = step - pipeline.simulation().spin_up_steps();
    collection.push_back({static_cast<double>(period_step) * pipeline.simulation().step_s(), file});
  }
  write("elements.csv", series.text());
  write("paraview/run.pvd", output::vtk_pvd_xml(collection));
  written.push_back("paraview/steps/ (" + std::to_string(collection.size()) + " .vtp files)");
  write("summary.json", run_summary_json(pipeline, timing));
  return written;
}

}  // namespace urbanray::cli
