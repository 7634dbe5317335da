// Names joined into one line for messages and help ("valid: a, b, c").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace urbanray {

inline std::string joined(const std::vector<std::string>& names,
                          std::string_view separator = ", ") {
  std::string text;
  for (const std::string& name : names) {
    if (!text.empty()) text += separator;
    text += name;
  }
  return text;
}

}  // namespace urbanray
