// Published fields (simulation/field_descriptor.h): their column names, their units as pictures
// show them, and the field state finding them by descriptor, not by name.
#include "simulation/field_descriptor.h"

#include <gtest/gtest.h>

#include "simulation/field_state.h"

namespace urbanray::simulation {
namespace {

inline constexpr FieldDescriptor kHeat{
    .name = "heat", .unit = "W/m2", .label = "heat", .description = "a test field", .mode = "heat"};
inline constexpr FieldDescriptor kAnotherHeat{.name = "heat",
                                              .unit = "W/m2",
                                              .label = "heat",
                                              .description = "the same name, another field",
                                              .mode = "heat"};
inline constexpr FieldDescriptor kShare{.name = "share",
                                        .unit = "",
                                        .label = "share",
                                        .description = "a fraction",
                                        .mode = "",
                                        .fraction = true};

TEST(ColumnName, NameAndSafeUnit) {
  EXPECT_EQ(column_name("surface_temperature", "K"), "surface_temperature_K");
  EXPECT_EQ(column_name("absorbed_shortwave", "W/m2"), "absorbed_shortwave_W_m2");
  EXPECT_EQ(column_name("wind", "m s-1"), "wind_m_s_1");
  EXPECT_EQ(column_name("sunlit_fraction", ""), "sunlit_fraction");
  EXPECT_EQ(column_name("sky_view_factor", "1"), "sky_view_factor");
  EXPECT_EQ(column_name("odd name", "K"), "odd_name_K");
  EXPECT_EQ(column_name(kHeat), "heat_W_m2");
}

TEST(DisplayUnit, TheUnitOrADashForARatio) {
  EXPECT_EQ(display_unit(kHeat), "W/m2");
  EXPECT_EQ(display_unit(kShare), "-");
}

TEST(FieldState, PublishedFieldsAreFoundByTheirDescriptorAndListedInOrder) {
  FieldState state(3);
  const Field<double> internal = state.add<double>("internal", "K", 1.0);
  const Field<double> share = state.add<double>(kShare, 0.5);
  const Field<double> heat = state.add<double>(kHeat);
  EXPECT_EQ(state.find(kHeat)->index, heat.index);
  EXPECT_EQ(state.find(kShare)->index, share.index);
  // A descriptor of the same name is another field: identity, not name, finds a field.
  EXPECT_FALSE(state.find(kAnotherHeat).has_value());
  EXPECT_EQ(state.published(), (std::vector<const FieldDescriptor*>{&kShare, &kHeat}));
  EXPECT_EQ(state.values(share)[2], 0.5);
  EXPECT_EQ(state.values(internal)[0], 1.0);
}

}  // namespace
}  // namespace urbanray::simulation
