#pragma once
#include <CLI/CLI.hpp>

#include <functional>

#include "app/run_options.h"

namespace slopelab::app {

// `slopelab study case.toml [-o DIR] [--resume]`: the rainfall-triggered
// slope study end to end (coupling/rainfall_study.h), then its report
// (DIR/report.html with the figures embedded, and the PNGs).
void register_study_command(CLI::App& app, RunOptions& options, std::function<int(RunOptions&)>& run);

}  // namespace slopelab::app
