#include "core/input_error.h"

namespace urbanray {

InputError::InputError(FileLocation location, const std::string& message)
    : std::runtime_error(location.to_string() + ": " + message),
      location_(std::move(location)),
      message_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), message_(message) {}

}  // namespace urbanray
