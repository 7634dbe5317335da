// Reading an input file whole, with the one message every reader gives when it cannot:
// "path: cannot read the <what>: no such file or no permission" (or ": it is a directory",
// ": read error"). Scene files, QUIC files, weather files, a run's files all come in here.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace urbanray {

// The file's bytes. `what` names it in the message: "scene file", "EPW weather file".
std::string read_text_file(const std::filesystem::path& path, std::string_view what);

}  // namespace urbanray
