// <cameras>: named pinhole cameras for `urbanray render` and `urbanray view`, with their
// defaults and checks.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/scene_loader.h"
#include "scene_test_support.h"

namespace urbanray::scene {
namespace {

using testing::scene_fails;
using testing::scene_with;
using testing::TempDir;

std::string cameras(const std::string& attributes) {
  return "  <cameras>\n    <camera " + attributes + "/>\n  </cameras>\n";
}

TEST(SceneCamera, ReadsEveryAttributeAndTheDefaults) {
  const TempDir dir;
  const Scene scene = load_scene(dir.write(
      "s.xml", scene_with("  <cameras>\n"
                          "    <camera name=\"street\" eye=\"5 -20 1.7\" look_at=\"5 30 10\" "
                          "up=\"0 0 2\" fov_deg=\"75\" width=\"640\" height=\"480\"/>\n"
                          "    <camera name=\"bird\" eye=\"0 0 100\" look_at=\"10 10 0\"/>\n"
                          "  </cameras>\n")));
  ASSERT_EQ(scene.cameras.size(), 2u);
  const Camera& street = scene.cameras[0];
  EXPECT_EQ(street.name, "street");
  EXPECT_EQ(street.eye_m, (Vec3{5, -20, 1.7}));
  EXPECT_EQ(street.look_at_m, (Vec3{5, 30, 10}));
  EXPECT_EQ(street.up, (Vec3{0, 0, 1}));  // normalised
  EXPECT_DOUBLE_EQ(street.fov_deg, 75.0);
  EXPECT_EQ(street.width, 640);
  EXPECT_EQ(street.height, 480);
  EXPECT_EQ(street.where.line, 3);
  const Camera& bird = scene.cameras[1];
  EXPECT_EQ(bird.up, (Vec3{0, 0, 1}));
  EXPECT_DOUBLE_EQ(bird.fov_deg, 60.0);
  EXPECT_EQ(bird.width, 1280);
  EXPECT_EQ(bird.height, 720);
}

TEST(SceneCamera, Errors) {
  // Line 3 is the <camera>: name at column 13, eye at 22, look_at at 34, the next at 50.
  EXPECT_TRUE(scene_fails(scene_with(cameras("name=\"a\" eye=\"1 2 3\" look_at=\"1 2 3\"")), 3, 34,
                          "<camera look_at=\"1 2 3\">: look_at must differ from eye (the camera "
                          "needs a direction to look in)"));
  EXPECT_TRUE(scene_fails(
      scene_with(cameras("name=\"a\" eye=\"0 0 0\" look_at=\"1 0 0\" up=\"2 0 0\"")), 3, 50,
      "<camera up=\"2 0 0\">: up must be a non-zero vector not parallel to look_at - eye"));
  EXPECT_TRUE(scene_fails(scene_with(cameras("name=\"a\" eye=\"0 0 9\" look_at=\"0 0 0\"")), 3, 5,
                          "<camera name=\"a\">: the camera looks straight up or down; give an "
                          "up=\"x y z\" not parallel to look_at - eye"));
  EXPECT_TRUE(
      scene_fails(scene_with(cameras("name=\"a\" eye=\"0 0 0\" look_at=\"1 0 0\" fov_deg=\"180\"")),
                  3, 50, "<camera fov_deg=\"180\">: fov_deg must be within (0, 180) degrees"));
  EXPECT_TRUE(
      scene_fails(scene_with(cameras("name=\"a\" eye=\"0 0 0\" look_at=\"1 0 0\" width=\"0\"")), 3,
                  50, "<camera width=\"0\">: width must be an integer within [1, 16384]"));
  EXPECT_TRUE(
      scene_fails(scene_with(cameras("name=\"a\" eye=\"0 0\" look_at=\"1 0 0\"")), 3, 22,
                  "<camera eye=\"0 0\">: expected three finite numbers \"x y z\", got '0 0'"));
}

TEST(SceneCamera, NamesAreUnique) {
  const TempDir dir;
  const auto file =
      dir.write("s.xml", scene_with("  <cameras>\n"
                                    "    <camera name=\"a\" eye=\"0 0 0\" look_at=\"1 0 0\"/>\n"
                                    "    <camera name=\"a\" eye=\"0 0 0\" look_at=\"0 1 0\"/>\n"
                                    "  </cameras>\n"));
  EXPECT_TRUE(testing::throws_input_error(
      [&] { load_scene(file); }, file.string(), 4, 5,
      "<camera name=\"a\">: duplicate camera name 'a' (first defined at " + file.string() +
          ":3:5)"));
}

}  // namespace
}  // namespace urbanray::scene
