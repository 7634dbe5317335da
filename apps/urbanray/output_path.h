// Checks on where the user asked us to write, done before any work so that a bad path fails
// at once and nothing is half-written.
#pragma once

#include <filesystem>

namespace urbanray::cli {

// The file's folder must exist; throws InputError otherwise.
void require_writable_file_location(const std::filesystem::path& file);
// Creates the folder (and parents) when missing; throws InputError if it is a file.
void prepare_output_directory(const std::filesystem::path& directory);

}  // namespace urbanray::cli
