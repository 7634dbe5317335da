// The orbit camera: orbiting keeps the distance to the target, pitch is clamped, panning moves
// eye and target by the same vector in the view plane, zooming scales the distance, and the
// frame it reports is the one the renderer builds from its camera.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "render/camera.h"
#include "viewer/orbit_camera.h"

namespace urbanray::viewer {
namespace {

constexpr double kTol = 1e-9;

render::Camera street_camera() {
  return render::Camera{.eye = {-40.0, -60.0, 35.0},
                        .look_at = {20.0, 20.0, 5.0},
                        .fov_deg = 50.0,
                        .width = 160,
                        .height = 90};
}

void expect_near(const Vec3& a, const Vec3& b, double tol = kTol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(OrbitCamera, StartsFromTheCameraItIsGiven) {
  const render::Camera camera = street_camera();
  const OrbitCamera orbit(camera);
  expect_near(orbit.target(), camera.look_at);
  expect_near(orbit.eye(), camera.eye, 1e-9);
  EXPECT_NEAR(orbit.distance_m(), length(camera.eye - camera.look_at), kTol);
  // From (-40, -60) toward (20, 20): looking north-east, azimuth atan2(60, 80).
  EXPECT_NEAR(orbit.yaw_rad(), std::atan2(60.0, 80.0), kTol);
  EXPECT_NEAR(orbit.pitch_rad(),
              std::asin(30.0 / std::sqrt(60.0 * 60.0 + 80.0 * 80.0 + 30.0 * 30.0)), kTol);
  const render::Camera again = orbit.camera(160, 90);
  EXPECT_EQ(again.width, 160);
  EXPECT_EQ(again.height, 90);
  EXPECT_EQ(again.fov_deg, 50.0);
}

TEST(OrbitCamera, ItsFrameIsTheRenderersFrame) {
  OrbitCamera orbit(street_camera());
  orbit.orbit(1.1, -0.3);
  const render::CameraFrame frame(orbit.camera(64, 48));
  expect_near(orbit.forward(), frame.forward());
  expect_near(orbit.right(), frame.right());
  expect_near(orbit.up(), frame.up());
  EXPECT_NEAR(orbit.right().z, 0.0, kTol);  // the horizon stays level
}

TEST(OrbitCamera, OrbitingKeepsTheDistanceToTheTarget) {
  OrbitCamera orbit(street_camera());
  const Vec3 target = orbit.target();
  const double distance = orbit.distance_m();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int i = 0; i < 100; ++i) {
    orbit.orbit(angle(random), angle(random));
    EXPECT_NEAR(length(orbit.eye() - target), distance, 1e-9 * distance);
    expect_near(orbit.target(), target);
    EXPECT_FALSE(orbit.camera(32, 24).problem()) << "after orbit " << i;
  }
}

TEST(OrbitCamera, PitchIsClampedShortOfStraightUpAndDown) {
  OrbitCamera orbit(street_camera());
  orbit.orbit(0.0, 10.0);
  EXPECT_DOUBLE_EQ(orbit.pitch_rad(), kMaxPitch_rad);
  EXPECT_GT(orbit.eye().z, orbit.target().z);  // above, looking down
  EXPECT_FALSE(orbit.camera(32, 24).problem());
  orbit.orbit(0.0, -20.0);
  EXPECT_DOUBLE_EQ(orbit.pitch_rad(), -kMaxPitch_rad);
  EXPECT_LT(orbit.eye().z, orbit.target().z);
  EXPECT_FALSE(orbit.camera(32, 24).problem());
  // A camera looking straight down starts 1 degree off the vertical, facing north.
  const OrbitCamera down(
      render::Camera{.eye = {0.0, 0.0, 100.0}, .look_at = {0.0, 0.0, 0.0}, .up = {0.0, 1.0, 0.0}});
  EXPECT_DOUBLE_EQ(down.pitch_rad(), kMaxPitch_rad);
  EXPECT_DOUBLE_EQ(down.yaw_rad(), 0.0);
  EXPECT_GT(down.forward().y, 0.0);
}

TEST(OrbitCamera, YawWrapsAroundAFullTurn) {
  OrbitCamera orbit(street_camera());
  const Vec3 eye = orbit.eye();
  orbit.orbit(2.0 * std::numbers::pi, 0.0);
  expect_near(orbit.eye(), eye, 1e-9);
  orbit.orbit(-7.0, 0.0);
  EXPECT_GE(orbit.yaw_rad(), 0.0);
  EXPECT_LT(orbit.yaw_rad(), 2.0 * std::numbers::pi);
}

TEST(OrbitCamera, PanningMovesEyeAndTargetByTheSameVectorInTheViewPlane) {
  OrbitCamera orbit(street_camera());
  const Vec3 eye = orbit.eye();
  const Vec3 target = orbit.target();
  const Vec3 forward = orbit.forward();
  orbit.pan(3.0, -4.0);
  const Vec3 eye_move = orbit.eye() - eye;
  const Vec3 target_move = orbit.target() - target;
  expect_near(eye_move, target_move, 1e-9);
  EXPECT_NEAR(length(target_move), 5.0, 1e-9);
  EXPECT_NEAR(dot(target_move, forward), 0.0, 1e-9);  // in the view plane
  expect_near(orbit.forward(), forward);              // the view turns not
}

TEST(OrbitCamera, APanDragKeepsTheGrabbedPointUnderTheMouse) {
  // A point at the target's depth that was under the cursor stays under it: after a drag by
  // (dx, dy) pixels, the old target appears (dx, dy) pixels from the image centre.
  OrbitCamera orbit(street_camera());
  const Vec3 target = orbit.target();
  orbit.pan_by_drag(12.0, -7.0, 90);
  const auto seen = render::CameraFrame(orbit.camera(160, 90)).project(target);
  ASSERT_TRUE(seen.has_value());
  EXPECT_NEAR(seen->x, 80.0 + 12.0, 1e-6);
  EXPECT_NEAR(seen->y, 45.0 - 7.0, 1e-6);
}

TEST(OrbitCamera, ZoomScalesTheDistanceAndKeepsTheTargetAndView) {
  OrbitCamera orbit(street_camera());
  const double distance = orbit.distance_m();
  const Vec3 target = orbit.target();
  const Vec3 forward = orbit.forward();
  orbit.zoom(0.5);
  EXPECT_NEAR(orbit.distance_m(), 0.5 * distance, 1e-9);
  EXPECT_NEAR(length(orbit.eye() - target), 0.5 * distance, 1e-9);
  expect_near(orbit.target(), target);
  expect_near(orbit.forward(), forward);
  orbit.zoom_by_scroll(2.0);  // two notches in
  EXPECT_NEAR(orbit.distance_m(), 0.5 * distance * kZoomPerScrollStep * kZoomPerScrollStep, 1e-9);
  orbit.zoom_by_scroll(-2.0);  // and out again
  EXPECT_NEAR(orbit.distance_m(), 0.5 * distance, 1e-9);
  orbit.zoom(1e-12);
  EXPECT_DOUBLE_EQ(orbit.distance_m(), kMinDistance_m);
  orbit.zoom(1e30);
  EXPECT_DOUBLE_EQ(orbit.distance_m(), kMaxDistance_m);
}

TEST(OrbitCamera, DraggingRightTurnsTheSceneWithTheMouse) {
  // The near side of the scene moves right with the mouse: a point between the eye and the
  // target (below the centre of the image, looking down) moves to the right in the image.
  OrbitCamera orbit(street_camera());
  const Vec3 near_point = orbit.target() - Vec3{orbit.forward().x, orbit.forward().y, 0.0} * 20.0;
  const auto before = render::CameraFrame(orbit.camera(160, 90)).project(near_point);
  const double yaw = orbit.yaw_rad();
  orbit.orbit_by_drag(10.0, 0.0);
  EXPECT_NEAR(orbit.yaw_rad(), yaw + 10.0 * kOrbitRadiansPerPixel, 1e-12);
  const auto after = render::CameraFrame(orbit.camera(160, 90)).project(near_point);
  ASSERT_TRUE(before && after);
  EXPECT_GT(after->x, before->x);
  // Dragging down raises the eye: the scene is seen more from above.
  const double pitch = orbit.pitch_rad();
  orbit.orbit_by_drag(0.0, 10.0);
  EXPECT_NEAR(orbit.pitch_rad(), pitch + 10.0 * kOrbitRadiansPerPixel, 1e-12);
}

}  // namespace
}  // namespace urbanray::viewer
