// The --backend option of the commands that trace rays: defaults to the factory's default and
// lists the backends this build has.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace urbanray::cli {

void add_backend_option(CLI::App& command, std::string& backend);

}  // namespace urbanray::cli
