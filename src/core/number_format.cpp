#include "core/number_format.h"

#include <array>
#include <charconv>
#include <cstdio>

#include "core/check.h"

namespace urbanray {

std::string format_number(double value) {
  if (value == 0.0) return "0";  // also turns -0 into 0
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  UR_CHECK_EQ(result.ec, std::errc(), "a double fits 32 characters");
  return std::string(buffer.data(), result.ptr);
}

std::string format_significant(double value, int digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

}  // namespace urbanray
