#include "materials/construction.h"

#include <string>

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace urbanray::materials {
namespace {

TEST(Construction, RejectsNonPhysicalLayers) {
  Construction bad = brick_wall();
  bad.layers[1].conductivity_W_mK = 0.0;
  try {
    validate(bad, "RedBrick");
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("RedBrick"), std::string::npos) << message;
    EXPECT_NE(message.find("layer 2"), std::string::npos) << message;
    EXPECT_NE(message.find("conductivity"), std::string::npos) << message;
  }
  EXPECT_THROW(validate(Construction{}, "empty"), InputError);
  Construction negative = concrete_roof();
  negative.layers[0].thickness_m = -0.01;
  EXPECT_THROW(validate(negative, "roof"), InputError);
  EXPECT_NO_THROW(validate(asphalt_ground(), "ground"));
  EXPECT_NEAR(asphalt_ground().thickness_m(), 1.0, 1e-12);
}

}  // namespace
}  // namespace urbanray::materials
