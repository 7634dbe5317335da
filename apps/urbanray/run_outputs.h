// The files `urbanray run` writes into its output folder (docs/outputs.md):
//   patches.csv, sensors.csv, elements.csv, paraview/run.pvd + paraview/steps/*.vtp,
//   summary.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "apps/urbanray/run_pipeline.h"

namespace urbanray::cli {

struct RunTiming {
  double setup_s = 0.0;  // scene, mesh, ray tracer, forcing
  double run_s = 0.0;    // the simulation
};

// Writes every file; returns their paths relative to `out`.
std::vector<std::string> write_run_outputs(const RunPipeline& pipeline, const RunTiming& timing,
                                           const std::filesystem::path& out);

// summary.json's text.
std::string run_summary_json(const RunPipeline& pipeline, const RunTiming& timing);

}  // namespace urbanray::cli
