#include "core/number_format.h"

#include <cstdlib>

#include <gtest/gtest.h>

namespace urbanray {
namespace {

TEST(NumberFormat, ShortestTextThatReadsBack) {
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(1.5), "1.5");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(-20.0), "-20");
  for (const double value : {1.0 / 3.0, 2.0e-17, 123456.789, -9.87654321e12}) {
    EXPECT_EQ(std::strtod(format_number(value).c_str(), nullptr), value);
  }
}

}  // namespace
}  // namespace urbanray
