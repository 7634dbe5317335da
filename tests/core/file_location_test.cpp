#include "core/file_location.h"
#include "core/input_error.h"

#include <gtest/gtest.h>

namespace urbanray {
namespace {

TEST(FileLocation, FormatsWhatIsKnown) {
  EXPECT_EQ((FileLocation{"a.xml", 3, 7}).to_string(), "a.xml:3:7");
  EXPECT_EQ((FileLocation{"a.xml", 3, 0}).to_string(), "a.xml:3");
  EXPECT_EQ((FileLocation{"a.xml", 0, 0}).to_string(), "a.xml");
}

TEST(InputError, PrefixesTheLocation) {
  const InputError error(FileLocation{"s.xml", 2, 5}, "<ground x0_m=\"a\">: expected a number");
  EXPECT_STREQ(error.what(), "s.xml:2:5: <ground x0_m=\"a\">: expected a number");
  EXPECT_EQ(error.location().line, 2);
  EXPECT_EQ(error.message(), "<ground x0_m=\"a\">: expected a number");
}

}  // namespace
}  // namespace urbanray
