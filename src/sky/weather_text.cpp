#include "sky/weather_text.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <system_error>

#include "core/input_error.h"

namespace urbanray::sky::detail {
namespace {

std::string_view trim(std::string_view text) {
  constexpr std::string_view kBlanks = " \t\r\n";
  const auto first = text.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kBlanks) - first + 1);
}

template <typename T>
std::optional<T> parse_whole(std::string_view text) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  // from_chars rejects a leading '+', which some writers emit.
  if (text.front() == '+' && text.size() > 1 && text[1] != '-') text.remove_prefix(1);
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || ptr != end) return std::nullopt;
  return value;
}

}  // namespace

std::string read_text_file(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(FileLocation{path.string(), 0, 0},
                     "cannot read the " + what + ": no such file or no permission");
  }
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    throw InputError(FileLocation{path.string(), 0, 0}, "cannot read the " + what + ": read error");
  }
  return text;
}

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
      field.text += std::string(line.substr(j, comma == std::string_view::npos ? comma : comma - j));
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
  constexpr std::string_view kBlanks = " \t\r";
  std::vector<TextWord> words;
  std::size_t end = 0;
  while (true) {
    const std::size_t start = line.find_first_not_of(kBlanks, end);
    if (start == std::string_view::npos) break;
    end = line.find_first_of(kBlanks, start);
    if (end == std::string_view::npos) end = line.size();
    words.push_back({line.substr(start, end - start), static_cast<int>(start) + 1});
  }
  return words;
}

std::optional<double> parse_finite_double(std::string_view text) {
  const auto value = parse_whole<double>(text);
  if (!value || !std::isfinite(*value)) return std::nullopt;
  return value;
}

std::optional<int> parse_int(std::string_view text) { return parse_whole<int>(text); }

bool is_leap_year(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

int days_in_month(int year, int month) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month < 1 || month > 12) return 0;
  if (month == 2 && is_leap_year(year)) return 29;
  return kDays[month - 1];
}

}  // namespace urbanray::sky::detail
