// Errors in what the user gave us (scene files, QUIC files, command-line values). The
// command-line front end reports them on stderr and exits with code 2 (kExitCodeInputError);
// everything else that throws is a bug or an environment failure (exit code 1).
#pragma once

#include <stdexcept>
#include <string>

#include "core/file_location.h"

namespace urbanray {

inline constexpr int kExitCodeInputError = 2;

class InputError : public std::runtime_error {
 public:
  // message: what is wrong, what was expected and the valid choices, e.g.
  //   "<building height_m=\"-3\">: expected a positive number of metres".
  InputError(FileLocation location, const std::string& message);
  // An error with no file behind it (a command-line value).
  explicit InputError(const std::string& message);

  const FileLocation& location() const { return location_; }
  // The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  FileLocation location_;
  std::string message_;
};

}  // namespace urbanray
