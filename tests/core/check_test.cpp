// Invariant checks (core/check.h): a failed check aborts naming the file, the condition and the
// message, and the comparison checks print both operands' values.
#include "core/check.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace urbanray {
namespace {

enum class Colour { red, green };

TEST(Check, PassingChecksDoNothingAndEvaluateTheirOperandsOnce) {
  int evaluations = 0;
  const auto counted = [&](int value) {
    ++evaluations;
    return value;
  };
  UR_CHECK(counted(1) == 1, "one");
  UR_CHECK_EQ(counted(2), 2, "two");
  UR_CHECK_NE(counted(2), 3, "not three");
  UR_CHECK_LT(counted(2), 3, "less");
  UR_CHECK_LE(counted(3), 3, "at most");
  UR_CHECK_GT(counted(4), 3, "more");
  UR_CHECK_GE(counted(3), 3, "at least");
  EXPECT_EQ(evaluations, 7);
}

TEST(Check, IntegersOfEitherSignednessCompareByValue) {
  const std::vector<int> v{1, 2, 3};
  UR_CHECK_GE(v.size(), 3, "three elements");
  UR_CHECK_LT(-1, v.size(), "-1 is less than any size");
  UR_CHECK_EQ(std::size_t{3}, 3, "equal values");
}

TEST(CheckDeathTest, AFailedComparisonPrintsBothOperands) {
  const std::size_t count = 3;
  const int limit = 2;
  EXPECT_DEATH(UR_CHECK_LT(count, limit, "fewer than the limit"),
               "check_test.cpp:[0-9]+: invariant violated: count < limit \\(fewer than the "
               "limit\\): count = 3, limit = 2");
  EXPECT_DEATH(UR_CHECK_EQ(0.5, 0.25, "halves"),
               "0.5 == 0.25 \\(halves\\): 0.5 = 0.5, 0.25 = 0.25");
  EXPECT_DEATH(UR_CHECK_EQ(Colour::red, Colour::green, "colours"), "= 0, Colour::green = 1");
  EXPECT_DEATH(UR_CHECK_EQ(std::string("a"), std::string("b"), "texts"), "= \"a\", .* = \"b\"");
  EXPECT_DEATH(UR_CHECK(count == 4, "four"), "invariant violated: count == 4 \\(four\\)");
}

TEST(CheckDeathTest, ANotANumberFailsEveryOrderingCheck) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DEATH(UR_CHECK_LE(nan, 1.0, "ordered"), "nan <= 1.0");
  EXPECT_DEATH(UR_CHECK_GE(nan, 1.0, "ordered"), "nan >= 1.0");
}

}  // namespace
}  // namespace urbanray
