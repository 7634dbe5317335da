#include "core/xml_element_reader.h"

#include <algorithm>

#include "core/joined.h"
#include "core/number_parsing.h"
#include "core/vec.h"

namespace urbanray {
namespace {

constexpr std::size_t kMaxValueInLabel = 40;

bool contains(const std::vector<std::string>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string shortened(std::string_view text) {
  std::string shown(text);
  if (shown.size() > kMaxValueInLabel) shown = shown.substr(0, kMaxValueInLabel - 3) + "...";
  return shown;
}

// Value parsers: whether the text parsed, and if not the error ("expected ..., got '...'").
std::optional<std::string> parse_value(std::string_view text, std::string& value) {
  value = std::string(text);
  return std::nullopt;
}

std::optional<std::string> parse_value(std::string_view text, double& value) {
  if (const auto parsed = parse_finite_double(text)) {
    value = *parsed;
    return std::nullopt;
  }
  const std::string quoted = "'" + std::string(trim_blanks(text)) + "'";
  if (parses_as_double(text)) return "expected a finite number, got " + quoted;
  return "expected a number, got " + quoted;
}

std::optional<std::string> parse_value(std::string_view text, std::int64_t& value) {
  if (const auto parsed = parse_int64(text)) {
    value = *parsed;
    return std::nullopt;
  }
  return "expected an integer, got '" + std::string(trim_blanks(text)) + "'";
}

std::optional<std::string> parse_value(std::string_view text, std::uint64_t& value) {
  if (const auto parsed = parse_uint64(text)) {
    value = *parsed;
    return std::nullopt;
  }
  return "expected a non-negative integer, got '" + std::string(trim_blanks(text)) + "'";
}

// "x y z": three finite numbers separated by blanks.
std::optional<std::string> parse_value(std::string_view text, Vec3& value) {
  const std::vector<Word> words = split_at_blanks(text);
  std::optional<double> components[3];
  if (words.size() == 3) {
    for (int i = 0; i < 3; ++i) components[i] = parse_finite_double(words[i].text);
  }
  if (!components[0] || !components[1] || !components[2]) {
    return "expected three finite numbers \"x y z\", got '" + std::string(trim_blanks(text)) + "'";
  }
  value = Vec3{*components[0], *components[1], *components[2]};
  return std::nullopt;
}

}  // namespace

std::string xml_attribute_label(std::string_view element, std::string_view attribute,
                                std::string_view value) {
  return "<" + std::string(element) + " " + std::string(attribute) + "=\"" + shortened(value) +
         "\">";
}

std::string xml_element_label(std::string_view element) { return "<" + std::string(element) + ">"; }

std::string xml_text_label(std::string_view element, std::string_view text) {
  return xml_element_label(element) + shortened(text) + "</" + std::string(element) + ">";
}

XmlElementReader::XmlElementReader(const XmlFile& file, pugi::xml_node element)
    : file_(file), element_(element), name_(element.name()), location_(file.location_of(element)) {}

void XmlElementReader::report(FileLocation where, const std::string& message) {
  if (!first_value_error_) first_value_error_.emplace(std::move(where), message);
}

template <typename T>
std::optional<XmlValue<T>> XmlElementReader::read(const char* attribute, bool required) {
  if (!contains(attributes_asked_, attribute)) attributes_asked_.emplace_back(attribute);
  const pugi::xml_attribute found = element_.attribute(attribute);
  if (!found) {
    if (required) {
      report(location_, xml_element_label(name_) + ": missing required attribute " + attribute);
    }
    return std::nullopt;
  }
  XmlValue<T> value;
  value.text = found.value();
  value.where = file_.location_of_attribute(element_, attribute);
  value.label = xml_attribute_label(name_, attribute, value.text);
  if (const auto error = parse_value(value.text, value.value)) {
    report(value.where, value.label + ": " + *error);
    return std::nullopt;
  }
  return value;
}

template <typename T>
std::optional<XmlValue<T>> XmlElementReader::optional_attribute(const char* attribute) {
  return read<T>(attribute, false);
}

template <typename T>
XmlValue<T> XmlElementReader::required_attribute(const char* attribute) {
  auto value = read<T>(attribute, true);
  return value ? std::move(*value) : XmlValue<T>{};
}

template std::optional<XmlValue<std::string>> XmlElementReader::optional_attribute(const char*);
template std::optional<XmlValue<double>> XmlElementReader::optional_attribute(const char*);
template std::optional<XmlValue<std::int64_t>> XmlElementReader::optional_attribute(const char*);
template std::optional<XmlValue<std::uint64_t>> XmlElementReader::optional_attribute(const char*);
template std::optional<XmlValue<Vec3>> XmlElementReader::optional_attribute(const char*);
template XmlValue<std::string> XmlElementReader::required_attribute(const char*);
template XmlValue<double> XmlElementReader::required_attribute(const char*);
template XmlValue<std::int64_t> XmlElementReader::required_attribute(const char*);
template XmlValue<std::uint64_t> XmlElementReader::required_attribute(const char*);
template XmlValue<Vec3> XmlElementReader::required_attribute(const char*);

std::vector<pugi::xml_node> XmlElementReader::children(const char* child) {
  if (!contains(children_asked_, child)) children_asked_.emplace_back(child);
  std::vector<pugi::xml_node> found;
  for (const pugi::xml_node node : element_.children(child)) found.push_back(node);
  return found;
}

std::optional<pugi::xml_node> XmlElementReader::optional_child(const char* child) {
  const std::vector<pugi::xml_node> found = children(child);
  if (found.empty()) return std::nullopt;
  if (found.size() > 1) {
    report(file_.location_of(found[1]),
           xml_element_label(child) + ": duplicate element in " + xml_element_label(name_) +
               " (first at " + file_.location_of(found[0]).to_string() + "); " +
               xml_element_label(name_) + " takes at most one " + xml_element_label(child));
  }
  return found.front();
}

pugi::xml_node XmlElementReader::required_child(const char* child) {
  const std::optional<pugi::xml_node> found = optional_child(child);
  if (!found) {
    report(location_,
           xml_element_label(name_) + ": missing required element " + xml_element_label(child));
    return {};
  }
  return *found;
}

std::vector<XmlTextSpan> XmlElementReader::text() {
  text_allowed_ = true;
  std::vector<XmlTextSpan> spans;
  for (const pugi::xml_node node : element_.children()) {
    if (node.type() == pugi::node_pcdata || node.type() == pugi::node_cdata) {
      const std::ptrdiff_t offset = node.offset_debug();
      spans.push_back(XmlTextSpan{node.value(), offset < 0 ? 0 : static_cast<std::size_t>(offset)});
    }
  }
  return spans;
}

void XmlElementReader::finish() {
  std::vector<std::string> seen;
  for (const pugi::xml_attribute attribute : element_.attributes()) {
    if (contains(seen, attribute.name())) {
      throw InputError(file_.location_of_attribute(element_, attribute.name(), 1),
                       "<" + name_ + " " + attribute.name() + ">: duplicate attribute (first at " +
                           file_.location_of_attribute(element_, attribute.name()).to_string() +
                           "); an attribute may appear once");
    }
    seen.emplace_back(attribute.name());
  }
  for (const pugi::xml_attribute attribute : element_.attributes()) {
    if (contains(attributes_asked_, attribute.name())) continue;
    const std::string valid = attributes_asked_.empty()
                                  ? xml_element_label(name_) + " takes no attributes"
                                  : "valid: " + joined(attributes_asked_);
    throw InputError(file_.location_of_attribute(element_, attribute.name()),
                     "<" + name_ + " " + attribute.name() + ">: unknown attribute; " + valid);
  }
  for (const pugi::xml_node child : element_.children()) {
    if (child.type() == pugi::node_element && !contains(children_asked_, child.name())) {
      const std::string valid = children_asked_.empty()
                                    ? xml_element_label(name_) + " takes no child elements"
                                    : "valid: " + joined(children_asked_);
      throw InputError(file_.location_of(child), xml_element_label(child.name()) +
                                                     ": unknown element in " +
                                                     xml_element_label(name_) + "; " + valid);
    }
    const bool is_text = child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata;
    if (is_text && !text_allowed_ && !trim_blanks(child.value()).empty()) {
      // Point at the first non-blank character, not at the blanks before it.
      const std::string_view value = child.value();
      const std::size_t skip = value.find_first_not_of(" \t\r\n");
      const std::ptrdiff_t offset = child.offset_debug();
      throw InputError(
          file_.location_at(static_cast<std::size_t>(std::max<std::ptrdiff_t>(offset, 0)) + skip),
          xml_element_label(name_) + ": unexpected text '" + shortened(trim_blanks(value)) + "'; " +
              xml_element_label(name_) + " takes no text");
    }
  }
  if (first_value_error_) throw *first_value_error_;
}

}  // namespace urbanray
