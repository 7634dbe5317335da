// The keys of docs/viewer.md's controls table, by their GLFW key codes.
#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "viewer/key_bindings.h"

namespace urbanray::viewer {
namespace {

TEST(KeyBindings, EveryKeyOfTheControlsTableHasItsAction) {
  const std::vector<std::pair<int, ViewAction>> table = {
      {GLFW_KEY_M, ViewAction::next_mode},        {GLFW_KEY_1, ViewAction::show_mode_1},
      {GLFW_KEY_2, ViewAction::show_mode_2},      {GLFW_KEY_3, ViewAction::show_mode_3},
      {GLFW_KEY_4, ViewAction::show_mode_4},      {GLFW_KEY_5, ViewAction::show_mode_5},
      {GLFW_KEY_6, ViewAction::show_mode_6},      {GLFW_KEY_7, ViewAction::show_mode_7},
      {GLFW_KEY_8, ViewAction::show_mode_8},      {GLFW_KEY_9, ViewAction::show_mode_9},
      {GLFW_KEY_0, ViewAction::show_mode_10},     {GLFW_KEY_KP_1, ViewAction::show_mode_1},
      {GLFW_KEY_KP_6, ViewAction::show_mode_6},   {GLFW_KEY_KP_0, ViewAction::show_mode_10},
      {GLFW_KEY_LEFT, ViewAction::previous_step}, {GLFW_KEY_COMMA, ViewAction::previous_step},
      {GLFW_KEY_RIGHT, ViewAction::next_step},    {GLFW_KEY_PERIOD, ViewAction::next_step},
      {GLFW_KEY_D, ViewAction::toggle_detail},    {GLFW_KEY_S, ViewAction::screenshot},
      {GLFW_KEY_F12, ViewAction::screenshot},     {GLFW_KEY_R, ViewAction::reset_view},
      {GLFW_KEY_ESCAPE, ViewAction::quit},        {GLFW_KEY_Q, ViewAction::quit},
  };
  for (const auto& [key, action] : table) {
    const auto mapped = action_for_key(key);
    ASSERT_TRUE(mapped.has_value()) << "key " << key;
    EXPECT_EQ(*mapped, action) << "key " << key;
  }
}

TEST(KeyBindings, EveryActionHasAKey) {
  std::set<ViewAction> reached;
  for (int key = GLFW_KEY_SPACE; key <= GLFW_KEY_LAST; ++key) {
    if (const auto action = action_for_key(key)) reached.insert(*action);
  }
  EXPECT_EQ(reached.size(), static_cast<std::size_t>(ViewAction::quit) + 1);
}

TEST(KeyBindings, OtherKeysDoNothing) {
  for (const int key : {GLFW_KEY_X, GLFW_KEY_MINUS, GLFW_KEY_F1, GLFW_KEY_SPACE, GLFW_KEY_UNKNOWN,
                        GLFW_KEY_LEFT_SHIFT}) {
    EXPECT_FALSE(action_for_key(key).has_value()) << "key " << key;
  }
}

}  // namespace
}  // namespace urbanray::viewer
