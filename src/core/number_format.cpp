#include "core/number_format.h"

#include <array>
#include <charconv>

#include "core/check.h"

namespace urbanray {

std::string format_number(double value) {
  if (value == 0.0) return "0";  // also turns -0 into 0
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  UR_CHECK_EQ(result.ec, std::errc(), "a double fits 32 characters");
  return std::string(buffer.data(), result.ptr);
}

}  // namespace urbanray
