// Writing scene files (`urbanray import`): numbers as attributes in their shortest exact form
// (core/number_format.h), so that reading the file back gives the same values.
#pragma once

#include <pugixml.hpp>

#include "core/number_format.h"

namespace urbanray::scene {

inline void set_number(pugi::xml_node node, const char* attribute, double value) {
  node.append_attribute(attribute).set_value(format_number(value).c_str());
}

}  // namespace urbanray::scene
