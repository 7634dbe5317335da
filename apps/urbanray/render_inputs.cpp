#include "apps/urbanray/render_inputs.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "apps/urbanray/render_time.h"
#include "core/check.h"
#include "core/input_error.h"
#include "output/element_field_view.h"
#include "output/element_series.h"
#include "output/patch_mean.h"
#include "rt/ray_tracer_factory.h"
#include "sky/forcing.h"
#include "viewfactor/view_factor_model.h"

namespace urbanray::cli {

namespace fs = std::filesystem;

// The scene and its geometry, when no pipeline owns them. On the heap: the element table and
// the ray tracer refer to the mesh beside them.
struct RenderInputs::OwnGeometry {
  scene::Scene scene;
  mesh::Mesh mesh;
  mesh::ElementTable elements;
  std::unique_ptr<rt::RayTracer> tracer;
};

namespace {

// The step field modes in the order of RenderInputs::step_values_.
constexpr std::array<render::RenderMode, 4> kStepFieldModes{
    render::RenderMode::temperature, render::RenderMode::shortwave, render::RenderMode::longwave,
    render::RenderMode::sunlit};

std::size_t step_field_index(render::RenderMode mode) {
  for (std::size_t i = 0; i < kStepFieldModes.size(); ++i) {
    if (kStepFieldModes[i] == mode) return i;
  }
  UR_CHECK(false, "a step field mode");
  return 0;
}

std::string in_quotes(const std::string& text) { return "\"" + text + "\""; }

// The run folder's summary.json: what it says about the run that rebuilding it needs.
struct RunSummary {
  std::string scene_name;
  std::size_t patches = 0;
  std::size_t elements = 0;
  std::size_t steps = 0;
  bool material_detail = false;
  int sample_grid_n = 0;
  int rays_per_point = 0;
};

RunSummary read_run_summary(const fs::path& path) {
  const FileLocation where{path.string(), 0, 0};
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(where, "cannot read the file; expected a run's summary.json");
  const nlohmann::json json =
      nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object()) {
    throw InputError(where, "not a JSON object; expected the summary.json `urbanray run` writes");
  }
  // Each value by its path, with an error naming the key and what was expected.
  const auto value = [&](const char* section, const char* key, auto check, const char* expected) {
    const nlohmann::json* node = &json;
    if (section != nullptr) {
      if (!json.contains(section) || !json.at(section).is_object()) {
        throw InputError(where, std::string(section) +
                                    ": missing; expected the summary.json `urbanray run` writes");
      }
      node = &json.at(section);
    }
    const std::string name = section != nullptr ? std::string(section) + "." + key : key;
    if (!node->contains(key) || !check(node->at(key))) {
      throw InputError(where, name + ": missing or not " + expected +
                                  "; expected the summary.json `urbanray run` writes");
    }
    return node->at(key);
  };
  const auto count = [](const nlohmann::json& v) { return v.is_number_unsigned(); };
  const auto positive = [](const nlohmann::json& v) {
    return v.is_number_integer() && v.get<std::int64_t>() > 0;
  };
  const auto string = [](const nlohmann::json& v) { return v.is_string(); };
  const auto boolean = [](const nlohmann::json& v) { return v.is_boolean(); };

  RunSummary summary;
  summary.scene_name = value(nullptr, "scene", string, "a text").get<std::string>();
  summary.patches = value("counts", "patches", count, "a count").get<std::size_t>();
  summary.elements = value("counts", "elements", count, "a count").get<std::size_t>();
  summary.steps = value("counts", "steps", count, "a count").get<std::size_t>();
  summary.material_detail =
      value("counts", "material_detail", boolean, "true or false").get<bool>();
  summary.sample_grid_n =
      value("monte_carlo", "sample_grid_n", positive, "a positive integer").get<int>();
  summary.rays_per_point =
      value("monte_carlo", "rays_per_point", positive, "a positive integer").get<int>();
  return summary;
}

[[noreturn]] void not_this_scene(const fs::path& run_directory, const scene::Scene& scene,
                                 const std::string& why) {
  throw InputError("--run " + run_directory.string() + ": the run does not belong to the scene " +
                   scene.source_path.string() + ": " + why +
                   "; render a run of this scene, or run it again (urbanray run)");
}

}  // namespace

RenderInputs::RenderInputs() = default;
RenderInputs::~RenderInputs() = default;

std::unique_ptr<RenderInputs> RenderInputs::with_own_geometry(scene::Scene scene,
                                                              bool material_detail,
                                                              const std::string& backend) {
  std::unique_ptr<RenderInputs> inputs(new RenderInputs());
  inputs->own_ = std::make_unique<OwnGeometry>();
  OwnGeometry& own = *inputs->own_;
  own.scene = std::move(scene);
  own.mesh = mesh::build_mesh(own.scene);
  own.elements =
      material_detail ? mesh::detailed_elements(own.mesh) : mesh::one_element_per_patch(own.mesh);
  own.tracer = rt::make_ray_tracer(backend, own.mesh);
  inputs->scene_ = &own.scene;
  inputs->mesh_ = &own.mesh;
  inputs->elements_ = &own.elements;
  inputs->tracer_ = own.tracer.get();
  inputs->render_tracer_ = rt::make_ray_tracer(backend, own.mesh, rt::PrimitiveSet::merged);
  inputs->material_detail_ = material_detail;
  if (material_detail) inputs->patch_elements_ = mesh::one_element_per_patch(own.mesh);
  inputs->sky_view_settings_ = viewfactor::view_factor_settings(own.scene.physics);
  return inputs;
}

std::unique_ptr<RenderInputs> RenderInputs::geometry(scene::Scene scene, bool material_detail,
                                                     const std::string& backend) {
  std::unique_ptr<RenderInputs> inputs =
      with_own_geometry(std::move(scene), material_detail, backend);
  const scene::Scene& the_scene = inputs->scene();
  if (the_scene.period) {
    for (const sky::LocalDateTime& time : period_step_times(*the_scene.period)) {
      inputs->steps_.push_back(
          {time, sky::format_iso(time), sun_direction_at(the_scene.location, time)});
    }
  }
  return inputs;
}

std::unique_ptr<RenderInputs> RenderInputs::from_run(scene::Scene scene,
                                                     const fs::path& run_directory,
                                                     const std::string& backend) {
  // Step 1: the run's files are there, and its summary says how to rebuild it.
  const std::string option = "--run " + run_directory.string();
  if (!fs::is_directory(run_directory)) {
    throw InputError(option +
                     ": no such folder; expected the output folder of a finished "
                     "`urbanray run` (with summary.json and elements.csv)");
  }
  for (const char* file : {"summary.json", "elements.csv"}) {
    if (!fs::is_regular_file(run_directory / file)) {
      throw InputError(option + ": " + file + " is missing; expected the output folder of a " +
                       "finished `urbanray run` (with summary.json and elements.csv)");
    }
  }
  const RunSummary summary = read_run_summary(run_directory / "summary.json");

  // Step 2: the geometry, with the element table rebuilt as the run built it.
  std::unique_ptr<RenderInputs> inputs =
      with_own_geometry(std::move(scene), summary.material_detail, backend);
  const scene::Scene& the_scene = inputs->scene();
  const mesh::Mesh& mesh = inputs->mesh();
  const mesh::ElementTable& elements = inputs->elements();
  if (summary.scene_name != the_scene.name) {
    not_this_scene(run_directory, the_scene,
                   "it is a run of scene " + in_quotes(summary.scene_name) + ", not of " +
                       in_quotes(the_scene.name));
  }
  if (summary.patches != mesh.patches.size()) {
    not_this_scene(run_directory, the_scene,
                   "it has " + std::to_string(summary.patches) + " patches, the scene's mesh " +
                       std::to_string(mesh.patches.size()));
  }
  const std::size_t element_count = elements.elements.size();
  if (summary.elements != element_count) {
    not_this_scene(run_directory, the_scene,
                   "it has " + std::to_string(summary.elements) + " elements, the scene's mesh " +
                       std::to_string(element_count) + " with material detail " +
                       (summary.material_detail ? "on" : "off"));
  }

  // Step 3: elements.csv, whose rows must be this table's elements, step by step.
  const fs::path series_path = run_directory / "elements.csv";
  inputs->series_ =
      std::make_unique<output::ElementSeriesTable>(output::read_element_series(series_path));
  const output::ElementSeriesTable& series = *inputs->series_;
  if (series.row_count() != element_count * summary.steps || summary.steps == 0) {
    throw InputError(FileLocation{series_path.string(), 0, 0},
                     "expected " + std::to_string(summary.steps) + " steps of " +
                         std::to_string(element_count) + " elements (summary.json), " +
                         "one row each, got " + std::to_string(series.row_count()) + " rows");
  }
  std::array<std::size_t, kStepFieldModes.size()> columns{};
  for (std::size_t i = 0; i < kStepFieldModes.size(); ++i) {
    const std::string_view label = field_description(kStepFieldModes[i]).column;
    const std::optional<std::size_t> column = series.find_column(label);
    if (!column) {
      throw InputError(FileLocation{series_path.string(), 1, 0},
                       "no column " + std::string(label) +
                           "; expected the columns `urbanray run` writes (docs/outputs.md)");
    }
    columns[i] = *column;
  }
  for (std::size_t row = 0; row < series.row_count(); ++row) {
    const std::size_t e = row % element_count;
    const int line = static_cast<int>(row) + 2;  // after the header, 1-based
    const mesh::Element& element = elements.elements[e];
    if (series.element[row] != e || series.patch[row] != element.patch_id ||
        series.surface_kind[row] != mesh.patches[element.patch_id].kind) {
      throw InputError(FileLocation{series_path.string(), line, 0},
                       "expected element " + std::to_string(e) + " of patch " +
                           std::to_string(element.patch_id) + " (" +
                           std::string(mesh::to_string(mesh.patches[element.patch_id].kind)) +
                           "), as the scene's mesh has it: the run does not belong to the "
                           "scene " +
                           the_scene.source_path.string());
    }
    if (series.time[row] != series.time[row - e]) {
      throw InputError(FileLocation{series_path.string(), line, 1},
                       "time " + in_quotes(series.time[row]) + ": expected " +
                           in_quotes(series.time[row - e]) + ", the time of the step's first row");
    }
  }

  // Step 4: the steps, their sun, and where each step's values are.
  std::map<std::string, Vec3> forcing_sun;
  if (the_scene.period && the_scene.weather) {
    for (const sky::ForcingStep& step :
         sky::compute_forcing(the_scene.location.site(), *the_scene.period, *the_scene.weather,
                              &inputs->warnings_)) {
      forcing_sun.emplace(sky::format_iso(step.time), viewfactor::sun_direction_of(step));
    }
  }
  for (std::size_t s = 0; s < summary.steps; ++s) {
    const std::size_t first_row = s * element_count;
    const std::string& iso = series.time[first_row];
    sky::LocalDateTime time;
    try {
      time = sky::parse_local_date_time(iso);
    } catch (const InputError& error) {
      throw InputError(FileLocation{series_path.string(), static_cast<int>(first_row) + 2, 1},
                       error.message());
    }
    const auto sun = forcing_sun.find(sky::format_iso(time));
    inputs->steps_.push_back(
        {time, iso,
         sun != forcing_sun.end() ? sun->second : sun_direction_at(the_scene.location, time)});
    std::array<std::span<const double>, 4> values;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      values[i] =
          std::span<const double>(series.values[columns[i]]).subspan(first_row, element_count);
    }
    inputs->step_values_.push_back(values);
  }
  for (std::size_t s = 1; s < inputs->steps_.size(); ++s) {
    if (sky::seconds_between(inputs->steps_[s - 1].time, inputs->steps_[s].time) <= 0.0) {
      throw InputError(
          FileLocation{series_path.string(), static_cast<int>(s * element_count) + 2, 1},
          "time " + in_quotes(inputs->steps_[s].time_iso) +
              ": expected steps in increasing time order");
    }
  }

  // The sky view factor as the run sampled it (on first use).
  inputs->sky_view_settings_.sample_grid_n = summary.sample_grid_n;
  inputs->sky_view_settings_.rays_per_point = summary.rays_per_point;
  return inputs;
}

std::unique_ptr<RenderInputs> RenderInputs::simulate(
    scene::Scene scene, RunOptions options, std::optional<std::size_t> last_period_step,
    const std::function<void(std::size_t, std::size_t)>& progress) {
  std::unique_ptr<RenderInputs> inputs(new RenderInputs());
  options.last_period_step = last_period_step;
  inputs->pipeline_ = std::make_unique<RunPipeline>(std::move(scene), options);
  RunPipeline& pipeline = *inputs->pipeline_;
  pipeline.run(progress);
  inputs->scene_ = &pipeline.scene();
  inputs->mesh_ = &pipeline.mesh();
  inputs->elements_ = &pipeline.elements();
  inputs->tracer_ = &pipeline.tracer();
  inputs->render_tracer_ =
      rt::make_ray_tracer(options.backend, pipeline.mesh(), rt::PrimitiveSet::merged);
  inputs->material_detail_ = options.material_detail;
  if (options.material_detail)
    inputs->patch_elements_ = mesh::one_element_per_patch(pipeline.mesh());
  inputs->warnings_ = pipeline.warnings();

  // The recorder's columns of the step field modes, by their elements.csv labels.
  const FieldRecorder& recorder = pipeline.recorder();
  std::array<std::size_t, kStepFieldModes.size()> columns{};
  for (std::size_t i = 0; i < kStepFieldModes.size(); ++i) {
    const std::string_view label = field_description(kStepFieldModes[i]).column;
    bool found = false;
    for (std::size_t c = 0; c < recorder.columns().size(); ++c) {
      const FieldRecorder::Column& column = recorder.columns()[c];
      if (output::field_column_name(column.name, column.unit) == label) {
        columns[i] = c;
        found = true;
      }
    }
    UR_CHECK(found, "the run pipeline records every step field of the render modes");
  }
  const std::vector<sky::ForcingStep>& forcing = pipeline.simulation().forcing();
  for (std::size_t r = 0; r < recorder.recorded_steps(); ++r) {
    const sky::ForcingStep& step = forcing[recorder.step_index(r)];
    inputs->steps_.push_back(
        {step.time, sky::format_iso(step.time), viewfactor::sun_direction_of(step)});
    std::array<std::span<const double>, 4> values;
    for (std::size_t i = 0; i < columns.size(); ++i) values[i] = recorder.values(r, columns[i]);
    inputs->step_values_.push_back(values);
  }
  // The pipeline's own sky view factors: nothing to compute.
  std::call_once(inputs->sky_view_once_, [&] {
    inputs->sky_view_ = pipeline.view_factor_model().view_factors().sky.sky_view_factor;
  });
  return inputs;
}

std::vector<sky::LocalDateTime> RenderInputs::step_times() const {
  std::vector<sky::LocalDateTime> times;
  times.reserve(steps_.size());
  for (const RenderStep& step : steps_) times.push_back(step.time);
  return times;
}

const std::vector<double>& RenderInputs::sky_view() const {
  std::call_once(sky_view_once_, [this] {
    sky_view_ = viewfactor::compute_view_factors(*mesh_, *elements_, *tracer_, sky_view_settings_,
                                                 scene_->settings.seed)
                    .sky.sky_view_factor;
  });
  return sky_view_;
}

std::span<const double> RenderInputs::element_values(render::RenderMode mode,
                                                     std::size_t step) const {
  UR_CHECK(has_field(mode), "the inputs have the mode's field");
  if (mode == render::RenderMode::sky_view) return sky_view();
  UR_CHECK_LT(step, step_values_.size(), "a step of the inputs");
  return step_values_[step][step_field_index(mode)];
}

FieldValues RenderInputs::field(render::RenderMode mode, std::size_t step,
                                bool material_detail) const {
  const render::FieldDescription description = field_description(mode);
  FieldValues field{std::string(description.label), std::string(description.unit), nullptr, {}};
  const std::span<const double> values = element_values(mode, step);
  if (material_detail || !material_detail_) {
    field.elements = elements_;
    field.values.assign(values.begin(), values.end());
  } else {
    field.elements = &patch_elements_;
    field.values = output::area_weighted_patch_means(*elements_, values);
  }
  return field;
}

render::ValueRange RenderInputs::field_range(render::RenderMode mode, bool material_detail) const {
  double low = INFINITY, high = -INFINITY;
  const std::size_t steps = mode == render::RenderMode::sky_view ? 1 : steps_.size();
  for (std::size_t step = 0; step < steps; ++step) {
    for (const double value : field(mode, step, material_detail).values) {
      if (!std::isfinite(value)) continue;
      low = std::min(low, value);
      high = std::max(high, value);
    }
  }
  if (!(low <= high)) return {0.0, 1.0};
  if (low == high) return {low - 0.5, high + 0.5};
  return {low, high};
}

}  // namespace urbanray::cli
