#include "render/camera.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/angles.h"
#include "core/number_format.h"

namespace urbanray::render {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// up within this angle of the view direction (sin of it) counts as parallel: the image's
// roll would be ill-defined.
constexpr double kParallelSine = 1e-6;

}  // namespace

std::optional<std::string> Camera::problem() const {
  if (!finite(eye) || !finite(look_at) || !finite(up) || !std::isfinite(fov_deg)) {
    return "camera values must be finite numbers";
  }
  if (width < 1 || height < 1) {
    return "image size must be at least 1x1 pixels, got " + std::to_string(width) + "x" +
           std::to_string(height);
  }
  if (!(fov_deg > 0.0 && fov_deg < 180.0)) {
    return "fov_deg must be in (0, 180), got " + format_number(fov_deg);
  }
  const Vec3 view = look_at - eye;
  if (length(view) == 0.0) return "eye and look_at are the same point";
  if (length(up) == 0.0) return "up must not be the zero vector";
  if (length(cross(normalize(view), normalize(up))) < kParallelSine) {
    return "up is parallel to the view direction (eye to look_at)";
  }
  return std::nullopt;
}

CameraFrame::CameraFrame(const Camera& camera) : camera_(camera) {
  if (const auto problem = camera.problem()) throw std::invalid_argument(*problem);
  // A right-handed frame: right = forward x up, the image's up = right x forward.
  forward_ = normalize(camera.look_at - camera.eye);
  right_ = normalize(cross(forward_, camera.up));
  up_ = cross(right_, forward_);
  half_height_ = std::tan(radians(0.5 * camera.fov_deg));
  half_width_ =
      half_height_ * static_cast<double>(camera.width) / static_cast<double>(camera.height);
}

rt::Ray CameraFrame::ray(int x, int y, Vec2 offset) const {
  // The image point in [-1, 1]^2 of the image plane, x to the right, y up.
  const double sx =
      2.0 * (static_cast<double>(x) + offset.x) / static_cast<double>(camera_.width) - 1.0;
  const double sy =
      1.0 - 2.0 * (static_cast<double>(y) + offset.y) / static_cast<double>(camera_.height);
  rt::Ray ray;
  ray.origin = to_float(camera_.eye);
  ray.direction =
      to_float(normalize(forward_ + right_ * (sx * half_width_) + up_ * (sy * half_height_)));
  return ray;
}

std::optional<Vec2> CameraFrame::project(const Vec3& point) const {
  const Vec3 d = point - camera_.eye;
  const double depth = dot(d, forward_);
  if (!(depth > 0.0)) return std::nullopt;
  const double sx = dot(d, right_) / (depth * half_width_);
  const double sy = dot(d, up_) / (depth * half_height_);
  return Vec2{0.5 * (sx + 1.0) * static_cast<double>(camera_.width),
              0.5 * (1.0 - sy) * static_cast<double>(camera_.height)};
}

}  // namespace urbanray::render
