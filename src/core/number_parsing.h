// Parsing of input text shared by every reader (scene XML, QUIC, EPW, UMEP): blank-separated
// words, and whole-string numbers by std::from_chars on the full text — no locale, no partial
// matches ("12m" is not 12) — with surrounding blanks ignored and a leading '+' accepted (some
// writers emit one).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace urbanray {

// The text without leading and trailing blanks (space, tab, CR, LF).
std::string_view trim_blanks(std::string_view text);

// A word of a blank-separated text and its 0-based offset in that text.
struct Word {
  std::string_view text;
  std::size_t offset = 0;
};
// The words of `text` separated by blanks (space, tab, CR, LF), in order.
std::vector<Word> split_at_blanks(std::string_view text);

// A finite double, or nullopt when the text is not a number or is "inf"/"nan".
std::optional<double> parse_finite_double(std::string_view text);
// Whether the whole text reads as a double, finite or not (to tell "abc" from "inf" in
// error messages).
bool parses_as_double(std::string_view text);
std::optional<int> parse_int(std::string_view text);
std::optional<std::int64_t> parse_int64(std::string_view text);
std::optional<std::uint64_t> parse_uint64(std::string_view text);

}  // namespace urbanray
