#include "core/text_file.h"

#include <fstream>
#include <iterator>
#include <system_error>

#include "core/input_error.h"

namespace urbanray {

std::string read_text_file(const std::filesystem::path& path, std::string_view what) {
  const FileLocation where{path.string()};
  const std::string cannot = "cannot read the " + std::string(what) + ": ";
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError(where, cannot + "it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, cannot + "no such file or no permission");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(where, cannot + "read error");
  return text;
}

}  // namespace urbanray
