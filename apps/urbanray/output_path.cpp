#include "apps/urbanray/output_path.h"

#include <cctype>
#include <system_error>

#include "core/input_error.h"

namespace urbanray::cli {

void require_writable_file_location(const std::filesystem::path& file) {
  const auto parent = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent)) {
    throw InputError("cannot write " + file.string() + ": folder " + parent.string() +
                     " does not exist");
  }
  if (std::filesystem::is_directory(file)) {
    throw InputError("cannot write " + file.string() + ": it is a folder; expected a file name");
  }
}

void require_png_location(const std::filesystem::path& file, const std::string& option) {
  require_writable_file_location(file);
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".png")
    throw InputError(option + " " + file.string() +
                     ": expected a .png file name (a PNG is written)");
}

void prepare_output_directory(const std::filesystem::path& directory) {
  if (std::filesystem::exists(directory) && !std::filesystem::is_directory(directory)) {
    throw InputError("--out " + directory.string() + ": exists and is not a folder");
  }
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    throw InputError("--out " + directory.string() + ": cannot create folder: " + error.message());
  }
}

}  // namespace urbanray::cli
