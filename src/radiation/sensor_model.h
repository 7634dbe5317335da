// Sensors: what a radiometer at a point receives, through the same ray tracer and the same
// radiation fields as the surfaces. At setup each sensor plane traces cosine-weighted rays
// once (viewfactor/point_view.h) and keeps what they reached: sky patches, elements, the
// ground beyond the domain. Each step then gives, for a plane facing n,
//   K = DNI max(0, n . s) v + pi sum_k w_k L_k + (svf - sum_k w_k) DHI + sum_j F_j B_j + beyond B_g
//   L = svf L_sky + sum_j F_j J_j + beyond J_g
// with v = 1 when the sensor's shadow ray toward the sun escapes (one ray per sensor and step),
// B_j and J_j the elements' outgoing shortwave and longwave this step, B_g and J_g the open
// ground beyond the domain (shortwave.h, longwave.h).
//
// A six-directional sensor is six planes facing up, down, north, east, south and west, as a
// radiometer station measures them (Thorsson, Lindberg, Eliasson & Holmer 2007, Int. J.
// Climatol. 27, 1983-1993): "down" (Kdown, Ldown) is what arrives from above, received by the
// upward-facing plane; "up" what arrives from below; "north" what arrives from the north,
// received by the plane facing north; and so on.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/body_posture.h"
#include "core/physics_settings.h"
#include "core/vec.h"
#include "radiation/longwave_model.h"
#include "radiation/shortwave_model.h"
#include "simulation/field_descriptor.h"
#include "simulation/model.h"
#include "viewfactor/point_view.h"
#include "viewfactor/view_factor_model.h"

namespace urbanray::radiation {

struct SensorPoint {
  std::string name;
  Vec3 position_m;
  bool six_directional = false;
  Vec3 normal{0, 0, 1};  // plane sensors: the way the plane faces
  // Six-directional sensors: the arms turned counter-clockwise seen from above, and the
  // posture its mean radiant temperature is for.
  double rotation_deg = 0.0;
  Posture posture = Posture::standing;
};

// Facing of the six planes, in the order down (from above), up, north, east, south, west.
inline constexpr std::array<Vec3, 6> kSixDirections = {
    Vec3{0, 0, 1}, Vec3{0, 0, -1}, Vec3{0, 1, 0}, Vec3{1, 0, 0}, Vec3{0, -1, 0}, Vec3{-1, 0, 0}};
// The six facings of a sensor whose arms are turned by rotation_deg counter-clockwise.
std::array<Vec3, 6> six_directions(double rotation_deg);

struct SensorReading {
  std::size_t step = 0;  // simulation step (spin-up steps are not recorded)
  std::uint32_t sensor = 0;
  // Six-directional sensors: received from above, below, north, east, south, west.
  std::array<double, 6> shortwave_W_m2{};
  std::array<double, 6> longwave_W_m2{};
  // Plane sensors: received by the plane.
  double plane_shortwave_W_m2 = 0.0;
  double plane_longwave_W_m2 = 0.0;
  // Six-directional sensors: the mean radiant temperature (mean_radiant_temperature.h).
  double mean_radiant_temperature_C = 0.0;
};

// The fields a sensor publishes each step (simulation/field_descriptor.h), in the order of
// sensors.csv's columns: K (shortwave) and L (longwave) received from above (down), below
// (up), north, east, south and west by a six-directional sensor, then the irradiance on a
// plane sensor's plane, then a six-directional sensor's mean radiant temperature. A sensor has
// the first twelve and the last, or the two between.
inline constexpr std::array<simulation::FieldDescriptor, 15> kSensorFields{
    simulation::sensor_field(
        "Kdown", "W/m2", "shortwave from above",
        "shortwave received from above by the upward-facing plane of a six-directional sensor"),
    simulation::sensor_field(
        "Kup", "W/m2", "shortwave from below",
        "shortwave received from below by the downward-facing plane of a six-directional sensor"),
    simulation::sensor_field(
        "Kn", "W/m2", "shortwave from the north",
        "shortwave received by the plane facing north of a six-directional sensor"),
    simulation::sensor_field(
        "Ke", "W/m2", "shortwave from the east",
        "shortwave received by the plane facing east of a six-directional sensor"),
    simulation::sensor_field(
        "Ks", "W/m2", "shortwave from the south",
        "shortwave received by the plane facing south of a six-directional sensor"),
    simulation::sensor_field(
        "Kw", "W/m2", "shortwave from the west",
        "shortwave received by the plane facing west of a six-directional sensor"),
    simulation::sensor_field(
        "Ldown", "W/m2", "longwave from above",
        "longwave received from above by the upward-facing plane of a six-directional sensor"),
    simulation::sensor_field(
        "Lup", "W/m2", "longwave from below",
        "longwave received from below by the downward-facing plane of a six-directional sensor"),
    simulation::sensor_field(
        "Ln", "W/m2", "longwave from the north",
        "longwave received by the plane facing north of a six-directional sensor"),
    simulation::sensor_field(
        "Le", "W/m2", "longwave from the east",
        "longwave received by the plane facing east of a six-directional sensor"),
    simulation::sensor_field(
        "Ls", "W/m2", "longwave from the south",
        "longwave received by the plane facing south of a six-directional sensor"),
    simulation::sensor_field(
        "Lw", "W/m2", "longwave from the west",
        "longwave received by the plane facing west of a six-directional sensor"),
    simulation::sensor_field("shortwave", "W/m2", "shortwave on the plane",
                             "shortwave received by a plane sensor"),
    simulation::sensor_field("longwave", "W/m2", "longwave on the plane",
                             "longwave received by a plane sensor"),
    simulation::sensor_field(
        "Tmrt", "C", "mean radiant temperature",
        "mean radiant temperature of a person at a six-directional sensor (six-directional "
        "method, Thorsson et al. 2007)"),
};

// The value of a field of kSensorFields in a reading of a sensor of that kind; nothing for the
// fields a sensor of its kind does not have.
std::optional<double> sensor_field_value(const SensorReading& reading, bool six_directional,
                                         const simulation::FieldDescriptor& field);

struct SensorSettings {
  int rays = kDefaultPhysics.sensor_rays;  // per sensor plane
  BelowHorizonMiss below_horizon_miss = kDefaultPhysics.below_horizon;
  std::uint64_t seed = 1;
};

class SensorModel final : public simulation::Model {
 public:
  // Runs after the longwave model; the models must outlive it.
  SensorModel(std::vector<SensorPoint> sensors, const viewfactor::ViewFactorModel& view_factors,
              const ShortwaveModel& shortwave, const LongwaveModel& longwave,
              SensorSettings settings);

  std::string_view name() const override { return "sensors"; }
  void setup(simulation::Simulation& simulation) override;
  void step(simulation::Simulation& simulation, const simulation::StepContext& step) override;

  const std::vector<SensorPoint>& sensors() const { return sensors_; }
  // Every sensor at every recorded step, step-major.
  const std::vector<SensorReading>& readings() const { return readings_; }
  // The planes' views (six per six-directional sensor, one per plane sensor, in order).
  const std::vector<viewfactor::PointView>& views() const { return views_; }
  std::uint64_t rays_traced() const { return rays_traced_; }

 private:
  struct Received {
    double shortwave_W_m2 = 0.0;
    double longwave_W_m2 = 0.0;
  };
  Received received(const viewfactor::PointView& view, const Vec3& normal, bool sun_visible,
                    std::span<const double> outgoing_shortwave,
                    std::span<const double> outgoing_longwave) const;

  std::vector<SensorPoint> sensors_;
  const viewfactor::ViewFactorModel& view_factors_;
  const ShortwaveModel& shortwave_;
  const LongwaveModel& longwave_;
  SensorSettings settings_;
  std::vector<viewfactor::PointView> views_;
  std::vector<std::size_t> first_view_;  // of each sensor
  std::vector<SensorReading> readings_;
  std::uint64_t rays_traced_ = 0;
};

}  // namespace urbanray::radiation
