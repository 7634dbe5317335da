#include "core/file_location.h"

namespace urbanray {

std::string FileLocation::to_string() const {
  std::string text = path;
  if (line > 0) {
    text += ":" + std::to_string(line);
    if (column > 0) text += ":" + std::to_string(column);
  }
  return text;
}

}  // namespace urbanray
