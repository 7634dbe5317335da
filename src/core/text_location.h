// Where a byte offset of a text is, as file:line:column: the one rule every reader of text
// uses in its messages (XML, JSON). Columns count UTF-8 characters; a tab is one column (as
// GCC reports columns).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_location.h"

namespace urbanray {

// The offset of the first byte of every line of the text (0 first).
std::vector<std::size_t> line_starts_of(std::string_view text);

// The location of `offset` (clamped to the text's end), given the text's line starts.
FileLocation location_at(const std::string& path, std::string_view text,
                         std::span<const std::size_t> line_starts, std::size_t offset);

}  // namespace urbanray
