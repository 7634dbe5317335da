// Where something came from in a user's input file: every parsed node keeps one, so that
// errors can point at file:line:column (pbrt's FileLoc).
#pragma once

#include <string>

namespace urbanray {

struct FileLocation {
  std::string path;  // as the user named it (or as resolved relative to the including file)
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown

  // "path:line:column", "path:line" or "path", whichever is known.
  std::string to_string() const;
};

}  // namespace urbanray
