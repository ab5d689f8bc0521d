#include "coupling/runout_run.h"

#include <unistd.h>

#include <cstdio>
#include <iomanip>
#include <iostream>

namespace slopelab::coupling {

namespace fs = std::filesystem;

void print_sph_progress(const sph::RunoutProgress& p) {
  const double remaining =
      p.steps_per_second > 0.0 && p.time > 0.0 ? (p.end_time - p.time) / p.time * p.steps / p.steps_per_second : 0.0;
  std::cerr << "\r  " << p.phase << ": t = " << std::fixed << std::setprecision(3) << p.time << " / " << p.end_time
            << " s, " << std::setprecision(0) << p.steps_per_second << " steps/s, ETA <= " << remaining
            << " s, E_k = " << std::scientific << std::setprecision(2) << p.kinetic_energy << " J/m   "
            << std::defaultfloat << std::flush;
}

RunoutRun run_runout(const core::Case& study_case, const WaterField& water, const fs::path& folder,
                     const RunSettings& run) {
  sph::RunoutOptions run_options;
  run_options.snapshot_folder = folder / "snapshots";
  // Checkpoints every sph.checkpoint_interval; --resume continues from the
  // last one (docs/sph.md).
  if (run.checkpoint) run_options.checkpoint_file = folder / "checkpoint.bin";
  run_options.resume = run.resume;
  run_options.nan_injection = run.nan_injection;
  // Pore water from [water] (phreatic line, ru, rising table, FE seepage):
  // effective stresses and the pore-pressure gradient force.
  run_options.pore_pressure = water.field_if_wet();
  const bool show_progress = run.progress && isatty(fileno(stderr));
  if (show_progress) run_options.progress = print_sph_progress;
  RunoutRun outcome{sph::run_runout(study_case, run_options), {}};
  if (show_progress) std::cerr << "\n";
  outcome.summary = sph::write_runout_outputs(study_case, outcome.result, folder, !run.progress);
  return outcome;
}

}  // namespace slopelab::coupling
