// An XML input file parsed by pugixml and kept together with its text, so that every element
// and attribute can be given back as a 1-based file:line:column (pbrt's FileLoc). In core so
// that every module reads its XML files (scene files, the material database, building types)
// the same way.
#pragma once

#include <cstddef>
#include <filesystem>
#include <pugixml.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_location.h"

namespace urbanray {

class XmlFile {
 public:
  // Reads and parses the file. `what` names the file in messages ("material file"). Throws
  // InputError "path: cannot read the <what>: ..." when it cannot be read and
  // "path:line:col: malformed XML: <pugixml's description>" on a syntax error.
  XmlFile(const std::filesystem::path& path, std::string_view what);
  // Parses `text` as if it had been read from `path` (tests, in-memory documents).
  XmlFile(std::string path, std::string text);

  XmlFile(const XmlFile&) = delete;
  XmlFile& operator=(const XmlFile&) = delete;

  const std::string& path() const { return path_; }
  const pugi::xml_document& document() const { return document_; }

  // The location of a byte offset into the text: column counts UTF-8 characters, a tab is
  // one column (as GCC reports columns).
  FileLocation location_at(std::size_t offset) const;
  // An element: the location of its '<'. Text nodes: their first character.
  FileLocation location_of(const pugi::xml_node& node) const;
  // An attribute of `element`: the first character of its name. pugixml keeps no offsets for
  // attributes, so the start tag is scanned for the name. Falls back to the element's
  // location. `occurrence` 1 finds the second attribute of that name (pugixml accepts
  // repeated attributes; readers report them).
  FileLocation location_of_attribute(const pugi::xml_node& element, std::string_view attribute_name,
                                     int occurrence = 0) const;

 private:
  void parse();

  std::string path_;
  std::string text_;
  std::vector<std::size_t> line_starts_;  // offset of the first byte of every line
  pugi::xml_document document_;
};

}  // namespace urbanray
