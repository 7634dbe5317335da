// Numbers in output files: the shortest text that reads back to the same double, so output is
// exact, deterministic and locale-independent.
#pragma once

#include <string>

namespace urbanray::output {

std::string format_number(double value);

}  // namespace urbanray::output
