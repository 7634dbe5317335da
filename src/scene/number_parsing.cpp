#include "scene/number_parsing.h"

#include <string>

namespace urbanray::scene {

std::string number_error(std::string_view text) {
  const std::string quoted = "'" + std::string(text) + "'";
  if (parses_as_double(text)) return "expected a finite number, got " + quoted;
  return "expected a number, got " + quoted;
}

}  // namespace urbanray::scene
