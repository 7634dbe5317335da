// Reading the ASCII arrays of a .vtp back, for the VTK writer's tests.
#pragma once

#include <charconv>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "core/number_parsing.h"

namespace urbanray::output::testing {

// The numbers of an ASCII DataArray, parsed by T's from_chars (float for Float32, so that a
// point reads back to the very float written).
template <typename T>
std::vector<T> array_values(const pugi::xml_node& data_array) {
  EXPECT_STREQ(data_array.attribute("format").value(), "ascii");
  std::vector<T> values;
  for (const Word& word : split_at_blanks(data_array.child_value())) {
    T value{};
    const auto result =
        std::from_chars(word.text.data(), word.text.data() + word.text.size(), value);
    EXPECT_TRUE(result.ec == std::errc() && result.ptr == word.text.data() + word.text.size())
        << "not a number: " << word.text;
    values.push_back(value);
  }
  return values;
}

// The child DataArray of `parent` named `name` (an empty node when there is none).
inline pugi::xml_node named_array(const pugi::xml_node& parent, const std::string& name) {
  return parent.find_child_by_attribute("DataArray", "Name", name.c_str());
}

}  // namespace urbanray::output::testing
