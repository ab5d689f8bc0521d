#pragma once
// `slopelab runout` (and `verify`): the SPH collapse of a case's section
// with the command's water, until at rest, and its result files.
#include <nlohmann/json.hpp>

#include <filesystem>

#include "core/case.h"
#include "coupling/pore_pressure_source.h"
#include "coupling/run_settings.h"
#include "sph/analyses/runout.h"
#include "sph/output/runout_output.h"

namespace slopelab::coupling {

struct RunoutRun {
  sph::RunoutResult result;
  nlohmann::json summary;  // as written to summary.json, with "figure_drawn"
};

// The runout (sph/analyses/runout.h) with effective stresses and the pore-pressure
// gradient force of `water`; snapshots into folder/snapshots, checkpoints
// every sph.checkpoint_interval with run.checkpoint (run.resume continues
// from the last one), progress on a terminal with run.progress; then
// summary.json, history.csv, surface.csv, particles.csv and, with
// runout.png (a warning on the terminal with run.progress when it cannot be
// drawn). The case has [sph].
RunoutRun run_runout(const core::Case& study_case, const WaterField& water, const std::filesystem::path& folder,
                     const RunSettings& run);

// An SPH phase's progress (simulated time, steps/s, ETA, kinetic energy) on
// one terminal line of stderr, rewritten in place.
void print_sph_progress(const sph::RunoutProgress& progress);

// The runout's files (sph/output/runout_output.h); a study writes them into its
// runout/ folder.
using sph::write_runout_outputs;

}  // namespace slopelab::coupling
