// The viewer's camera controller: the eye orbits a target point at a distance, turned by yaw
// and pitch (z up), panned in the view plane and zoomed by distance; mouse drags and scroll
// steps become those motions. It produces the render::Camera of each frame.
#pragma once

#include <numbers>

#include "core/angles.h"
#include "core/vec.h"
#include "render/camera.h"

namespace urbanray::viewer {

// Pitch stays inside +-89 degrees, so the view is never parallel to the up axis +z.
inline constexpr double kMaxPitch_rad = radians(89.0);
// Orbit speed of a mouse drag: a drag across 628 pixels turns the view by pi.
inline constexpr double kOrbitRadiansPerPixel = 0.005;
// One scroll step (a wheel notch) moves the eye to this share of its distance (zoom in).
inline constexpr double kZoomPerScrollStep = 0.85;
// The distance stays in [kMinDistance_m, kMaxDistance_m].
inline constexpr double kMinDistance_m = 0.1;
inline constexpr double kMaxDistance_m = 1.0e7;

class OrbitCamera {
 public:
  OrbitCamera() = default;
  // The orbit of a camera: target = look_at, distance = |eye - look_at|, the yaw and pitch of
  // the view (pitch clamped to +-kMaxPitch_rad, so a camera looking straight down is tilted by
  // 1 degree), its field of view. The camera's own up vector is not kept: the orbit's is +z.
  // camera must be valid (Camera::problem() empty).
  explicit OrbitCamera(const render::Camera& camera);

  const Vec3& target() const { return target_; }
  double distance_m() const { return distance_m_; }
  // Azimuth of the viewing direction, clockwise from north (0: looking north, pi/2: east).
  double yaw_rad() const { return yaw_rad_; }
  // Elevation of the eye above the target as seen from it (positive: looking down).
  double pitch_rad() const { return pitch_rad_; }
  double fov_deg() const { return fov_deg_; }

  Vec3 eye() const;
  Vec3 forward() const;  // unit, eye toward target
  Vec3 right() const;    // unit, horizontal: the image's x
  Vec3 up() const;       // unit, right x forward: the image's up (-y)

  // Turns the eye around the target: yaw by d_yaw (wrapped to [0, 2 pi)), pitch by d_pitch
  // (clamped). The distance to the target does not change.
  void orbit(double d_yaw_rad, double d_pitch_rad);
  // Moves target and eye together by right * d_right_m + up * d_up_m.
  void pan(double d_right_m, double d_up_m);
  // Multiplies the distance by factor (> 0), clamped to [kMinDistance_m, kMaxDistance_m];
  // the target stays.
  void zoom(double factor);

  // A left-button drag by (dx, dy) pixels (x right, y down): dragging right turns the scene
  // with the mouse (yaw += k dx), dragging down shows it more from above (pitch += k dy).
  void orbit_by_drag(double dx_px, double dy_px);
  // A right- or middle-button drag: the point at the target's depth under the mouse follows
  // it, for a viewport viewport_height_px pixels high.
  void pan_by_drag(double dx_px, double dy_px, int viewport_height_px);
  // Scroll by `steps` wheel notches (positive: away from the user, zoom in).
  void zoom_by_scroll(double steps);

  // The metres at the target's depth that one pixel of a viewport this high spans.
  double metres_per_pixel(int viewport_height_px) const;

  // The pinhole camera of the current orbit (up +z), width x height pixels.
  render::Camera camera(int width, int height) const;

 private:
  Vec3 target_{0.0, 0.0, 0.0};
  double distance_m_ = 100.0;
  double yaw_rad_ = 0.0;
  double pitch_rad_ = 0.5;
  double fov_deg_ = 60.0;
};

}  // namespace urbanray::viewer
