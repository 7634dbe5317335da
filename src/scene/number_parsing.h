// Whole-string number parsing for scene and QUIC input: std::from_chars on the full text (no
// locale, no partial matches: "12m" is an error, not 12), surrounding blanks ignored.
#pragma once

// format_number (core/number_format.h) writes numbers back: scene files written from it
// round-trip bit for bit.
#include "core/number_format.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace urbanray::scene {

// The text without leading and trailing blanks (space, tab, CR, LF).
std::string_view trim_blanks(std::string_view text);

// A word of a blank-separated list and its offset in the list's text.
struct Word {
  std::string_view text;
  std::size_t offset = 0;
};
// The blank-separated words of `text`, in order.
std::vector<Word> split_at_blanks(std::string_view text);

// A finite double, or nullopt when the text is not a number or is "inf"/"nan".
std::optional<double> parse_finite_double(std::string_view text);
// Whether from_chars reads the whole text as a double, finite or not (to tell "abc" from
// "inf" in error messages).
bool parses_as_double(std::string_view text);
std::optional<std::int64_t> parse_int64(std::string_view text);
std::optional<std::uint64_t> parse_uint64(std::string_view text);

// "expected a number, got 'abc'" or "expected a finite number, got 'inf'", for a text that
// parse_finite_double rejected.
std::string number_error(std::string_view text);

}  // namespace urbanray::scene
