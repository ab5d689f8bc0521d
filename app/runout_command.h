#pragma once
#include <nlohmann/json.hpp>

#include <filesystem>

#include "app/run_options.h"
#include "core/case.h"
#include "sph/runout.h"

namespace slopelab::app {

// `slopelab runout`: SPH collapse of the section under gravity until at
// rest; writes summary.json, history.csv, surface.csv, particles.csv,
// snapshots/particles.xdmf (+ HDF5) and runout.png.
int run_runout(const RunOptions& options);

// The runout's files in `folder` (also a study's runout/ folder): the
// summary (returned, with "figure_drawn"), the CSV tables and runout.png.
nlohmann::json write_runout_outputs(const core::Case& study_case, const sph::RunoutResult& result,
                                    const std::filesystem::path& folder, bool quiet);

}  // namespace slopelab::app
