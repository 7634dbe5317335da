// The picture modes of `urbanray render` and `urbanray view`: names, which are fields, and
// the elements.csv column each field reads (docs/outputs.md).
#include "render/render_mode.h"

#include <gtest/gtest.h>

namespace urbanray::render {
namespace {

TEST(RenderMode, NamesReadBack) {
  for (const RenderMode mode : kRenderModes)
    EXPECT_EQ(render_mode_from_string(to_string(mode)), mode);
  EXPECT_FALSE(render_mode_from_string("temperatur").has_value());
  EXPECT_EQ(render_mode_names(), "visual, temperature, shortwave, longwave, sky_view, sunlit");
}

TEST(RenderMode, FieldsAndTheirColumns) {
  EXPECT_FALSE(is_field_mode(RenderMode::visual));
  EXPECT_TRUE(is_field_mode(RenderMode::sky_view));
  EXPECT_FALSE(is_step_field_mode(RenderMode::sky_view));
  EXPECT_TRUE(is_step_field_mode(RenderMode::sunlit));
  EXPECT_EQ(field_description(RenderMode::temperature).column, "surface_temperature_K");
  EXPECT_EQ(field_description(RenderMode::temperature).unit, "K");
  EXPECT_EQ(field_description(RenderMode::shortwave).column, "absorbed_shortwave_W_m2");
  EXPECT_EQ(field_description(RenderMode::longwave).column, "incoming_longwave_W_m2");
  EXPECT_EQ(field_description(RenderMode::sunlit).column, "sunlit_fraction");
  EXPECT_EQ(field_description(RenderMode::sky_view).column, "");
}

}  // namespace
}  // namespace urbanray::render
