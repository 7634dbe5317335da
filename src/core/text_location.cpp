#include "core/text_location.h"

#include <algorithm>

namespace urbanray {

std::vector<std::size_t> line_starts_of(std::string_view text) {
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') starts.push_back(i + 1);
  }
  return starts;
}

FileLocation location_at(const std::string& path, std::string_view text,
                         std::span<const std::size_t> line_starts, std::size_t offset) {
  offset = std::min(offset, text.size());
  const auto next_line = std::upper_bound(line_starts.begin(), line_starts.end(), offset);
  const std::size_t line_index = static_cast<std::size_t>(next_line - line_starts.begin()) - 1;
  int column = 1;
  for (std::size_t i = line_starts[line_index]; i < offset; ++i) {
    // UTF-8 continuation bytes (10xxxxxx) do not start a character.
    if ((static_cast<unsigned char>(text[i]) & 0xC0u) != 0x80u) ++column;
  }
  return FileLocation{path, static_cast<int>(line_index) + 1, column};
}

}  // namespace urbanray
