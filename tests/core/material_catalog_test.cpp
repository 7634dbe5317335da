#include "materials/material_catalog.h"

#include <gtest/gtest.h>

namespace urbanray::materials {
namespace {

TEST(MaterialCatalog, FindsEveryNameItLists) {
  const auto& catalog = MaterialCatalog::builtin();
  for (const auto name : catalog.names()) {
    const auto id = catalog.find(name);
    ASSERT_TRUE(id.has_value()) << name;
    EXPECT_EQ(catalog.name(*id), name);
  }
  EXPECT_FALSE(catalog.find("unobtainium").has_value());
}

TEST(MaterialCatalog, DefaultsAreThoseOfQes) {
  const auto& catalog = MaterialCatalog::builtin();
  EXPECT_EQ(catalog.name(catalog.default_wall()), "red_brick");
  EXPECT_EQ(catalog.name(catalog.default_roof()), "tar_paper");
}

}  // namespace
}  // namespace urbanray::materials
