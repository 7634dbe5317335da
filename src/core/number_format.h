// Numbers in output files and messages: the shortest text that reads back to the same double, so
// output is exact, deterministic and locale-independent.
#pragma once

#include <string>

namespace urbanray {

std::string format_number(double value);

}  // namespace urbanray
