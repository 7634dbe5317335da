// Stage 1 of scene loading (parse -> describe -> instantiate, as Mitsuba 3 loads scenes): the
// scene file's text parsed by pugixml, kept together with the text so that every node and
// attribute can be given back as a 1-based file:line:column.
#pragma once

#include <cstddef>
#include <filesystem>
#include <pugixml.hpp>
#include <string>
#include <vector>

#include "core/file_location.h"

namespace urbanray::scene {

class XmlSource {
 public:
  // Reads and parses the file. Throws InputError "path: cannot read ..." when it cannot be
  // read and "path:line:col: malformed XML: <pugixml's description>" on a syntax error.
  explicit XmlSource(const std::filesystem::path& path);
  // Parses `text` as if it had been read from `path` (tests, in-memory documents).
  XmlSource(std::string path, std::string text);

  XmlSource(const XmlSource&) = delete;
  XmlSource& operator=(const XmlSource&) = delete;

  const std::string& path() const { return path_; }
  const pugi::xml_document& document() const { return document_; }

  // The location of a byte offset into the text: column counts UTF-8 characters, a tab is
  // one column (as GCC reports columns).
  FileLocation location_at(std::size_t offset) const;
  // An element: the location of its '<'. Text nodes: their first character.
  FileLocation location_of(const pugi::xml_node& node) const;
  // An attribute of `element`: the location of the first character of its name. pugixml keeps
  // no offsets for attributes, so the element's start tag is scanned for `name=`. Falls back
  // to the element's location when the attribute is not found. `occurrence` 1 finds the
  // second attribute of that name (pugixml accepts repeated attributes; we report them).
  FileLocation location_of_attribute(const pugi::xml_node& element, std::string_view attribute_name,
                                     int occurrence = 0) const;

 private:
  void parse();

  std::string path_;
  std::string text_;
  std::vector<std::size_t> line_starts_;  // offset of the first byte of every line
  pugi::xml_document document_;
};

}  // namespace urbanray::scene
