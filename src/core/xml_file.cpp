#include "core/xml_file.h"

#include "core/text_location.h"

#include <algorithm>

#include "core/input_error.h"
#include "core/text_file.h"

namespace urbanray {
namespace {

bool is_xml_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

}  // namespace

XmlFile::XmlFile(const std::filesystem::path& path, std::string_view what)
    : path_(path.string()), text_(read_text_file(path, what)) {
  parse();
}

XmlFile::XmlFile(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
  parse();
}

void XmlFile::parse() {
  line_starts_ = line_starts_of(text_);
  // Line ends are left as they are (no parse_eol): pugixml then never shifts text inside its
  // buffer, so node offsets map straight onto the file.
  const unsigned options = pugi::parse_default & ~pugi::parse_eol;
  const pugi::xml_parse_result result =
      document_.load_buffer(text_.data(), text_.size(), options, pugi::encoding_utf8);
  if (!result) {
    const std::size_t offset = std::min(
        static_cast<std::size_t>(std::max<std::ptrdiff_t>(result.offset, 0)), text_.size());
    throw InputError(location_at(offset), std::string("malformed XML: ") + result.description());
  }
}

FileLocation XmlFile::location_at(std::size_t offset) const {
  return urbanray::location_at(path_, text_, line_starts_, offset);
}

FileLocation XmlFile::location_of(const pugi::xml_node& node) const {
  std::size_t offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(node.offset_debug(), 0));
  // For elements pugixml points at the name; the user looks for the '<' before it.
  if (node.type() == pugi::node_element && offset > 0 && offset <= text_.size() &&
      text_[offset - 1] == '<') {
    --offset;
  }
  return location_at(offset);
}

FileLocation XmlFile::location_of_attribute(const pugi::xml_node& element,
                                            std::string_view attribute_name, int occurrence) const {
  const std::ptrdiff_t element_offset = element.offset_debug();
  if (element_offset < 0) return location_of(element);
  // Scan the start tag: name, then (blank* attribute-name blank* '=' blank* quoted-value)*.
  // pugixml has accepted the document, so the tag is well formed.
  std::size_t i = static_cast<std::size_t>(element_offset);
  const std::size_t n = text_.size();
  while (i < n && !is_xml_blank(text_[i]) && text_[i] != '/' && text_[i] != '>') ++i;
  while (i < n) {
    while (i < n && is_xml_blank(text_[i])) ++i;
    if (i >= n || text_[i] == '/' || text_[i] == '>') break;
    const std::size_t name_start = i;
    while (i < n && !is_xml_blank(text_[i]) && text_[i] != '=') ++i;
    if (std::string_view(text_).substr(name_start, i - name_start) == attribute_name &&
        occurrence-- == 0) {
      return location_at(name_start);
    }
    while (i < n && text_[i] != '"' && text_[i] != '\'') ++i;
    if (i >= n) break;
    const char quote = text_[i];
    const std::size_t close = text_.find(quote, i + 1);
    if (close == std::string::npos) break;
    i = close + 1;
  }
  return location_of(element);
}

}  // namespace urbanray
