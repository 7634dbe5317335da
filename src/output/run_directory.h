// The files of a finished run in its output folder (docs/outputs.md):
//   patches.csv, sensors.csv, element_table.csv, elements.csv,
//   paraview/run.pvd + paraview/steps/*.vtp, summary.json.
// The columns of elements.csv and sensors.csv and the arrays of the .vtp files are the run's
// published fields (pipeline/field_registry.h), in registry order. Each file is written
// atomically (core/atomic_file.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace urbanray::pipeline {
class Run;
}

namespace urbanray::output {

// Writes every file into `out` (which must exist); returns their paths relative to it.
std::vector<std::string> write_run_directory(const pipeline::Run& run,
                                             const std::filesystem::path& out);

}  // namespace urbanray::output
