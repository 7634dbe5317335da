// Output files are written whole or not at all: the text goes to a temporary file beside the
// target, which is renamed over it only once it is complete and flushed.
#pragma once

#include <filesystem>
#include <string_view>

namespace urbanray {

// Throws std::runtime_error (naming the path) when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace urbanray
