// Text plumbing shared by the weather-file readers (EPW, UMEP met): reading a file whole,
// splitting it into lines (LF or CRLF), and CSV fields with quotes honoured. Internal to the
// sky module; numbers are parsed by core/number_parsing.h, dates by sky/local_time.h.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_location.h"

namespace urbanray::sky::detail {

struct TextLine {
  std::string_view text;  // without the line end (LF or CRLF)
  int number = 0;         // 1-based
};
// The lines of `text`; a UTF-8 byte-order mark is dropped and a final line end does not
// open an empty last line.
std::vector<TextLine> split_lines(std::string_view text);

struct TextField {
  std::string text;  // unquoted: "a,b" -> a,b and "" inside quotes -> "
  int column = 0;    // 1-based character column where the field starts
};
// The comma-separated fields of one line (RFC 4180 quoting). An unterminated quote throws
// an InputError at `where` (its column set to the quote's).
std::vector<TextField> split_csv(std::string_view line, const FileLocation& where);

struct TextWord {
  std::string_view text;
  int column = 0;  // 1-based
};
// The blank-separated (space, tab) words of one line.
std::vector<TextWord> split_words(std::string_view line);

}  // namespace urbanray::sky::detail
