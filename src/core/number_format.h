// Numbers in output files and messages: the shortest text that reads back to the same double, so
// output is exact, deterministic and locale-independent.
#pragma once

#include <string>

namespace urbanray {

std::string format_number(double value);

// `digits` significant digits as printf's %.*g writes them ("0.204", "1.73e-06" for 3): for
// messages, where a short number reads better than an exact one.
std::string format_significant(double value, int digits);

}  // namespace urbanray
