// The pinhole camera: rays by the field of view, validation, projection back to the image.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "render/camera.h"

namespace urbanray::render {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

Camera north_camera() {
  Camera camera;
  camera.eye = {1.0, 2.0, 3.0};
  camera.look_at = {1.0, 12.0, 3.0};  // looking north
  camera.fov_deg = 60.0;
  camera.width = 64;
  camera.height = 48;
  return camera;
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(dot(normalize(a), normalize(b)), -1.0, 1.0));
}

TEST(Camera, TheImageCentreLooksAlongTheView) {
  const CameraFrame frame(north_camera());
  // The image centre is the corner shared by pixels (31, 23) and (32, 24).
  const rt::Ray ray = frame.ray(32, 24, {0.0, 0.0});
  EXPECT_NEAR(ray.direction.x, 0.0, 1e-7);
  EXPECT_NEAR(ray.direction.y, 1.0, 1e-7);
  EXPECT_NEAR(ray.direction.z, 0.0, 1e-7);
  EXPECT_EQ(to_double(ray.origin), Vec3(1.0, 2.0, 3.0));
  EXPECT_EQ(ray.t_min, 0.0f);
  EXPECT_EQ(ray.t_max, rt::kInfinity);
  EXPECT_NEAR(length(to_double(ray.direction)), 1.0, 1e-6);
}

TEST(Camera, EdgesAndCornersAreAtTheFieldOfView) {
  const CameraFrame frame(north_camera());
  const Vec3 forward{0.0, 1.0, 0.0};
  const double half_height = std::tan(30.0 * kDegree);
  const double half_width = half_height * 64.0 / 48.0;
  // Top edge centre: half the vertical fov above the view, up is +z.
  const Vec3 top = to_double(frame.ray(32, 0, {0.0, 0.0}).direction);
  EXPECT_NEAR(angle_between(top, forward), 30.0 * kDegree, 1e-6);
  EXPECT_GT(top.z, 0.0);
  // Bottom edge: y = 48 is the bottom of the last row.
  const Vec3 bottom = to_double(frame.ray(32, 47, {0.0, 1.0}).direction);
  EXPECT_NEAR(angle_between(bottom, forward), 30.0 * kDegree, 1e-6);
  EXPECT_LT(bottom.z, 0.0);
  // Left edge: x = 0 is west (looking north, right is east).
  const Vec3 left = to_double(frame.ray(0, 24, {0.0, 0.0}).direction);
  EXPECT_NEAR(angle_between(left, forward), std::atan(half_width), 1e-6);
  EXPECT_LT(left.x, 0.0);
  // The top-left corner: the diagonal half-angle, to the west and up.
  const Vec3 corner = to_double(frame.ray(0, 0, {0.0, 0.0}).direction);
  EXPECT_NEAR(angle_between(corner, forward), std::atan(std::hypot(half_width, half_height)), 1e-6);
  EXPECT_NEAR(corner.x / corner.y, -half_width, 1e-6);
  EXPECT_NEAR(corner.z / corner.y, half_height, 1e-6);
  // The bottom-right corner mirrors it.
  const Vec3 opposite = to_double(frame.ray(63, 47, {1.0, 1.0}).direction);
  EXPECT_NEAR(opposite.x / opposite.y, half_width, 1e-6);
  EXPECT_NEAR(opposite.z / opposite.y, -half_height, 1e-6);
}

TEST(Camera, TheUpVectorRollsTheImage) {
  Camera camera = north_camera();
  camera.up = {1.0, 0.0, 0.0};  // east is up in the image: right is down (-z)
  const CameraFrame frame(camera);
  EXPECT_NEAR(frame.up().x, 1.0, 1e-12);
  EXPECT_NEAR(frame.right().z, -1.0, 1e-12);
  const Vec3 top = to_double(frame.ray(32, 0, {0.0, 0.0}).direction);
  EXPECT_GT(top.x, 0.0);
}

TEST(Camera, ProjectionInvertsTheRays) {
  const CameraFrame frame(north_camera());
  for (const auto& [x, y] :
       {std::pair{0, 0}, std::pair{17, 40}, std::pair{63, 47}, std::pair{32, 5}}) {
    const rt::Ray ray = frame.ray(x, y, {0.25, 0.75});
    const Vec3 point = to_double(ray.origin) + to_double(ray.direction) * 37.0;
    const auto pixel = frame.project(point);
    ASSERT_TRUE(pixel.has_value());
    EXPECT_NEAR(pixel->x, x + 0.25, 1e-4);
    EXPECT_NEAR(pixel->y, y + 0.75, 1e-4);
  }
  EXPECT_FALSE(frame.project({1.0, 1.0, 3.0}).has_value()) << "behind the eye";
}

TEST(Camera, InvalidCamerasSayWhy) {
  const auto problem_of = [](auto change) {
    Camera camera = north_camera();
    change(camera);
    return camera.problem().value_or("");
  };
  EXPECT_FALSE(north_camera().problem().has_value());
  EXPECT_EQ(problem_of([](Camera& c) { c.look_at = c.eye; }), "eye and look_at are the same point");
  EXPECT_EQ(problem_of([](Camera& c) {
              c.up = {0.0, -2.0, 0.0};
            }),
            "up is parallel to the view direction (eye to look_at)");
  EXPECT_EQ(problem_of([](Camera& c) {
              c.up = {0.0, 0.0, 0.0};
            }),
            "up must not be the zero vector");
  EXPECT_EQ(problem_of([](Camera& c) { c.fov_deg = 0.0; }), "fov_deg must be in (0, 180), got 0");
  EXPECT_EQ(problem_of([](Camera& c) { c.fov_deg = 180.0; }),
            "fov_deg must be in (0, 180), got 180");
  EXPECT_EQ(problem_of([](Camera& c) { c.width = 0; }),
            "image size must be at least 1x1 pixels, got 0x48");
  EXPECT_EQ(problem_of([](Camera& c) { c.eye.x = std::nan(""); }),
            "camera values must be finite numbers");
  Camera bad = north_camera();
  bad.height = -3;
  try {
    const CameraFrame frame(bad);
    FAIL() << "an invalid camera must throw";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "image size must be at least 1x1 pixels, got 64x-3");
  }
}

}  // namespace
}  // namespace urbanray::render
