// The pipeline: models run in the order they were joined, phase by phase, and share typed
// per-element fields. The example models here are the ones docs/models.md walks through.
#include "simulation/simulation.h"

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rt/ray_tracer_factory.h"

namespace urbanray::simulation {
namespace {

// An example model: per element, the running sum of air temperature x time (degree hours),
// a field other models can read through the handle it publishes.
class DegreeHours final : public Model {
 public:
  explicit DegreeHours(std::vector<std::string>& log) : log_(log) {}
  std::string_view name() const override { return "degree_hours"; }
  void setup(Simulation& simulation) override {
    log_.push_back("setup degree_hours");
    degree_hours = simulation.state().add<double>("degree_hours", "K h", 0.0);
  }
  void initialise(Simulation&) override { log_.push_back("initialise degree_hours"); }
  void step(Simulation& simulation, const StepContext& step) override {
    log_.push_back("step " + std::to_string(step.index) + " degree_hours");
    for (double& value : simulation.state().values(degree_hours)) {
      value += (step.forcing->air_temperature_C + 273.15) * step.step_s / 3600.0;
    }
  }
  void finish(Simulation&) override { log_.push_back("finish degree_hours"); }

  Field<double> degree_hours;

 private:
  std::vector<std::string>& log_;
};

// A model downstream: copies what DegreeHours has at each step (so it must run after it).
class Follower final : public Model {
 public:
  Follower(std::vector<std::string>& log, const DegreeHours& source) : log_(log), source_(source) {}
  std::string_view name() const override { return "follower"; }
  void setup(Simulation& simulation) override {
    log_.push_back("setup follower");
    seen = simulation.state().add<double>("seen", "K h", -1.0);
    // The handle is valid once the producer's setup ran: setup goes in pipeline order.
    EXPECT_TRUE(source_.degree_hours.valid());
  }
  void step(Simulation& simulation, const StepContext& step) override {
    log_.push_back("step " + std::to_string(step.index) + " follower");
    const auto from = simulation.state().values(source_.degree_hours);
    const auto to = simulation.state().values(seen);
    for (std::size_t i = 0; i < to.size(); ++i) to[i] = from[i];
  }
  Field<double> seen;

 private:
  std::vector<std::string>& log_;
  const DegreeHours& source_;
};

TEST(Simulation, RunsModelsInOrderPhaseByPhaseAndSharesTypedFields) {
  const mesh::Mesh mesh;  // no geometry needed by these models
  const auto tracer = rt::make_ray_tracer("brute_force", mesh);
  std::vector<sky::ForcingStep> forcing(3);
  forcing[0].air_temperature_C = 10.0;
  forcing[1].air_temperature_C = 20.0;
  forcing[2].air_temperature_C = 30.0;
  Simulation simulation(mesh, 5, *tracer, forcing, 1800.0);  // 5 elements, half-hour steps
  std::vector<std::string> log;
  auto& degree_hours = simulation.add(std::make_unique<DegreeHours>(log));
  auto& follower = simulation.add(std::make_unique<Follower>(log, degree_hours));
  simulation.run();

  const std::vector<std::string> expected = {
      "setup degree_hours", "setup follower",      "initialise degree_hours", "step 0 degree_hours",
      "step 0 follower",    "step 1 degree_hours", "step 1 follower",         "step 2 degree_hours",
      "step 2 follower",    "finish degree_hours"};
  EXPECT_EQ(log, expected);

  // (283.15 + 293.15 + 303.15) K x 0.5 h for every element, seen by the follower as well.
  const double total = (283.15 + 293.15 + 303.15) * 0.5;
  for (const double value : simulation.state().values(degree_hours.degree_hours)) {
    EXPECT_NEAR(value, total, 1e-9);
  }
  for (const double value : simulation.state().values(follower.seen))
    EXPECT_NEAR(value, total, 1e-9);

  const auto fields = simulation.state().double_fields();
  ASSERT_EQ(fields.size(), 2u);
  EXPECT_EQ(fields[0].name, "degree_hours");
  EXPECT_EQ(fields[0].unit, "K h");
  EXPECT_EQ(fields[1].name, "seen");
  const auto times = simulation.model_times();
  ASSERT_EQ(times.size(), 2u);
  EXPECT_EQ(times[0].name, "degree_hours");
  EXPECT_GE(times[0].seconds, 0.0);
}

TEST(FieldState, FieldsOfSeveralTypes) {
  FieldState state(3);
  const Field<double> temperature = state.add<double>("surface_temperature", "K", 293.15);
  const Field<std::uint8_t> sunlit = state.add<std::uint8_t>("sunlit", "", 1);
  state.values(temperature)[1] = 300.0;
  EXPECT_EQ(state.values(temperature)[0], 293.15);
  EXPECT_EQ(state.values(temperature)[1], 300.0);
  EXPECT_EQ(state.values(sunlit)[2], 1);
  EXPECT_EQ(state.double_fields().size(), 1u);  // only doubles are listed for output
  EXPECT_EQ(state.element_count(), 3u);
}

TEST(FieldStateDeathTest, AHandleOfAnotherTypeIsABug) {
  FieldState state(1);
  const Field<double> temperature = state.add<double>("t", "K");
  const Field<float> wrong{temperature.index};
  EXPECT_DEATH(state.values(wrong), "the field's handle has its type");
}

}  // namespace
}  // namespace urbanray::simulation
