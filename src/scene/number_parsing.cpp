#include "scene/number_parsing.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace urbanray::scene {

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

std::string number_error(std::string_view text) {
  const std::string quoted = "'" + std::string(text) + "'";
  if (parses_as_double(text)) return "expected a finite number, got " + quoted;
  return "expected a number, got " + quoted;
}

}  // namespace urbanray::scene
