#include "core/number_parsing.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace urbanray {
namespace {

template <typename T>
std::optional<T> parse_whole(std::string_view text) {
  text = trim_blanks(text);
  // from_chars rejects a leading '+'.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') {
    text.remove_prefix(1);
  }
  if (text.empty()) return std::nullopt;
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || ptr != end) return std::nullopt;
  return value;
}

}  // namespace

std::string_view trim_blanks(std::string_view text) {
  constexpr std::string_view kBlanks = " \t\r\n";
  const auto first = text.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(kBlanks);
  return text.substr(first, last - first + 1);
}

std::vector<Word> split_at_blanks(std::string_view text) {
  constexpr std::string_view kBlanks = " \t\r\n";
  std::vector<Word> words;
  std::size_t end = 0;
  while (true) {
    const std::size_t start = text.find_first_not_of(kBlanks, end);
    if (start == std::string_view::npos) break;
    end = std::min(text.find_first_of(kBlanks, start), text.size());
    words.push_back({text.substr(start, end - start), start});
  }
  return words;
}

bool parses_as_double(std::string_view text) { return parse_whole<double>(text).has_value(); }

std::optional<double> parse_finite_double(std::string_view text) {
  const auto value = parse_whole<double>(text);
  if (!value || !std::isfinite(*value)) return std::nullopt;
  return value;
}

std::optional<int> parse_int(std::string_view text) { return parse_whole<int>(text); }

std::optional<std::int64_t> parse_int64(std::string_view text) {
  return parse_whole<std::int64_t>(text);
}

std::optional<std::uint64_t> parse_uint64(std::string_view text) {
  return parse_whole<std::uint64_t>(text);
}

}  // namespace urbanray
