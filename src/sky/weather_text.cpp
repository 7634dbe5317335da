#include "sky/weather_text.h"

#include <charconv>
#include <cmath>

#include "core/input_error.h"
#include "core/number_parsing.h"

namespace urbanray::sky::detail {
std::vector<TextLine> split_lines(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<TextLine> lines;
  int number = 1;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({line, number++});
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

std::vector<TextField> split_csv(std::string_view line, const FileLocation& where) {
  std::vector<TextField> fields;
  std::size_t i = 0;
  while (true) {
    TextField field;
    field.column = static_cast<int>(i) + 1;
    // A field is quoted when its first non-blank character is a quote (EPW writers put a
    // blank before quotes now and then).
    std::size_t start = i;
    while (start < line.size() && line[start] == ' ') ++start;
    if (start < line.size() && line[start] == '"') {
      std::size_t j = start + 1;
      bool closed = false;
      while (j < line.size()) {
        if (line[j] == '"') {
          if (j + 1 < line.size() && line[j + 1] == '"') {
            field.text += '"';
            j += 2;
            continue;
          }
          closed = true;
          ++j;
          break;
        }
        field.text += line[j++];
      }
      if (!closed) {
        FileLocation at = where;
        at.column = static_cast<int>(start) + 1;
        throw InputError(at, "unterminated quoted field; expected a closing '\"' on this line");
      }
      // Anything between the closing quote and the next comma is kept (blanks, mostly).
      const std::size_t comma = line.find(',', j);
      field.text +=
          std::string(line.substr(j, comma == std::string_view::npos ? comma : comma - j));
      fields.push_back(std::move(field));
      if (comma == std::string_view::npos) break;
      i = comma + 1;
    } else {
      const std::size_t comma = line.find(',', i);
      field.text = std::string(line.substr(i, comma == std::string_view::npos ? comma : comma - i));
      fields.push_back(std::move(field));
      if (comma == std::string_view::npos) break;
      i = comma + 1;
    }
  }
  return fields;
}

std::vector<TextWord> split_words(std::string_view line) {
  std::vector<TextWord> words;
  for (const Word& word : split_at_blanks(line)) {
    words.push_back({word.text, static_cast<int>(word.offset) + 1});
  }
  return words;
}

}  // namespace urbanray::sky::detail
