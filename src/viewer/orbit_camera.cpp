#include "viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/check.h"

namespace urbanray::viewer {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double wrap_angle(double angle_rad) {
  const double wrapped = std::fmod(angle_rad, kTwoPi);
  return wrapped < 0.0 ? wrapped + kTwoPi : wrapped;
}

}  // namespace

OrbitCamera::OrbitCamera(const render::Camera& camera)
    : target_(camera.look_at), fov_deg_(camera.fov_deg) {
  UR_CHECK(!camera.problem(), "the orbit starts from a valid camera");
  const Vec3 offset = camera.eye - camera.look_at;  // target -> eye
  distance_m_ = std::clamp(length(offset), kMinDistance_m, kMaxDistance_m);
  pitch_rad_ = std::clamp(std::asin(std::clamp(offset.z / length(offset), -1.0, 1.0)),
                          -kMaxPitch_rad, kMaxPitch_rad);
  // The view looks along -offset; straight down (no horizontal part) it keeps yaw 0: north up.
  const bool vertical = offset.x == 0.0 && offset.y == 0.0;
  yaw_rad_ = vertical ? 0.0 : wrap_angle(std::atan2(-offset.x, -offset.y));
}

Vec3 OrbitCamera::forward() const {
  // The unit view direction of azimuth yaw (clockwise from north) and elevation -pitch.
  const double horizontal = std::cos(pitch_rad_);
  return {std::sin(yaw_rad_) * horizontal, std::cos(yaw_rad_) * horizontal, -std::sin(pitch_rad_)};
}

Vec3 OrbitCamera::eye() const { return target_ - forward() * distance_m_; }

Vec3 OrbitCamera::right() const {
  // forward x z, normalised: (cos yaw, -sin yaw, 0), horizontal whatever the pitch.
  return {std::cos(yaw_rad_), -std::sin(yaw_rad_), 0.0};
}

Vec3 OrbitCamera::up() const { return cross(right(), forward()); }

void OrbitCamera::orbit(double d_yaw_rad, double d_pitch_rad) {
  yaw_rad_ = wrap_angle(yaw_rad_ + d_yaw_rad);
  pitch_rad_ = std::clamp(pitch_rad_ + d_pitch_rad, -kMaxPitch_rad, kMaxPitch_rad);
}

void OrbitCamera::pan(double d_right_m, double d_up_m) {
  target_ += right() * d_right_m + up() * d_up_m;
}

void OrbitCamera::zoom(double factor) {
  UR_CHECK_GT(factor, 0.0, "a zoom factor is positive");
  distance_m_ = std::clamp(distance_m_ * factor, kMinDistance_m, kMaxDistance_m);
}

void OrbitCamera::orbit_by_drag(double dx_px, double dy_px) {
  orbit(kOrbitRadiansPerPixel * dx_px, kOrbitRadiansPerPixel * dy_px);
}

void OrbitCamera::pan_by_drag(double dx_px, double dy_px, int viewport_height_px) {
  // The scene follows the mouse, so the camera moves the other way: left for a drag to the
  // right, up for a drag down (image y runs down).
  const double m_per_px = metres_per_pixel(viewport_height_px);
  pan(-dx_px * m_per_px, dy_px * m_per_px);
}

void OrbitCamera::zoom_by_scroll(double steps) { zoom(std::pow(kZoomPerScrollStep, steps)); }

double OrbitCamera::metres_per_pixel(int viewport_height_px) const {
  // The image plane at the target's depth is 2 d tan(fov / 2) high (pinhole camera).
  const double half_fov_rad = radians(0.5 * fov_deg_);
  return 2.0 * distance_m_ * std::tan(half_fov_rad) /
         static_cast<double>(std::max(viewport_height_px, 1));
}

render::Camera OrbitCamera::camera(int width, int height) const {
  return render::Camera{.eye = eye(),
                        .look_at = target_,
                        .up = {0.0, 0.0, 1.0},
                        .fov_deg = fov_deg_,
                        .width = width,
                        .height = height};
}

}  // namespace urbanray::viewer
