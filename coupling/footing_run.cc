#include "coupling/footing_run.h"

#include <unistd.h>

#include <cstdio>
#include <iomanip>
#include <iostream>

#include "core/figures.h"
#include "core/output.h"
#include "core/section_json.h"
#include "core/units.h"
#include "fem/mechanics/footing_output.h"
#include "fem/mpi_session.h"
#include "fem/mechanics/strip_footing.h"
#include "sph/output/footing_output.h"
#include "sph/analyses/strip_footing.h"

namespace slopelab::coupling {

namespace fs = std::filesystem;

nlohmann::json run_fem_footing(const core::Case& study_case, const WaterField& water, const fs::path& folder,
                               const RunSettings& run) {
  fs::create_directories(folder);
  fem::FootingOptions footing_options;
  footing_options.vtu_path = folder / "footing_final.vtu";
  // A checkpoint after every settlement step (each rank its part under
  // mpirun); --resume continues from it (docs/fem-srm.md).
  if (run.checkpoint) footing_options.checkpoint_file = folder / "footing_checkpoint.bin";
  footing_options.resume = run.resume;
  footing_options.nan_injection = run.nan_injection;
  // Under `mpirun -np N` every rank runs the footing on its share of the
  // mesh and ends with the same curve; rank 0 prints and writes the tables
  // and the figure (the VTU file is written by all ranks together).
  const bool output_rank = fem::is_output_rank();
  footing_options.progress = run.progress && output_rank;
  // The curve so far, after every step: a killed run leaves it readable.
  const double width = study_case.footing->width;
  if (output_rank)
    footing_options.curve_changed = [&folder, width](const std::vector<fem::FootingCurvePoint>& curve) {
      core::write_file_atomically(folder / "footing_curve.csv", fem::footing_curve_csv(curve, width));
    };
  const fem::FootingResult result = fem::run_strip_footing(study_case, *water, footing_options);
  nlohmann::json summary = core::summary_header("footing", study_case.path, study_case.title, study_case.input_json);
  summary["footing"] = fem::footing_summary_json(study_case, result);
  summary["section"] = core::section_json(study_case);
  if (!output_rank) return summary;
  // footing_curve.csv holds the whole curve already (curve_changed).
  core::write_file_atomically(folder / "summary.json", summary.dump(2) + "\n");
  if (run.figure) core::draw_figure("plot_footing.py", folder, !run.progress);
  return summary;
}


nlohmann::json run_sph_footing(const core::Case& study_case, const WaterField& water, const fs::path& folder,
                               const RunSettings& run) {
  fs::create_directories(folder);
  sph::SphFootingOptions footing_options;
  footing_options.snapshot_folder = folder;
  // Checkpoints every sph.checkpoint_interval of penetration time; --resume
  // continues from the last one (docs/sph.md).
  if (run.checkpoint) footing_options.checkpoint_file = folder / "footing_checkpoint.bin";
  footing_options.resume = run.resume;
  footing_options.nan_injection = run.nan_injection;
  // The curve so far, after every point: a killed run leaves it readable.
  const double width = study_case.footing->width;
  footing_options.curve_changed = [&folder, width](const std::vector<sph::SphFootingSample>& curve) {
    core::write_file_atomically(folder / "footing_curve.csv", sph::footing_curve_csv(curve, width));
  };
  // Progress on a terminal only (settlement, pressure, steps/s, ETA).
  const bool show_progress = run.progress && isatty(fileno(stderr));
  if (show_progress)
    footing_options.progress = [](const sph::SphFootingProgress& p) {
      if (p.phase != "penetration") {
        std::cerr << "  " << p.phase << "...\n";
        return;
      }
      const double remaining = p.settlement > 0.0 && p.steps_per_second > 0.0
                                   ? (p.final_settlement - p.settlement) / p.settlement * p.steps / p.steps_per_second
                                   : 0.0;
      std::cerr << "\r  penetration: s = " << std::fixed << std::setprecision(4) << p.settlement << " / "
                << p.final_settlement << " m, q = " << std::setprecision(1) << p.pressure / core::kilo << " kPa, "
                << std::setprecision(0) << p.steps_per_second << " steps/s, ETA " << remaining << " s   "
                << std::defaultfloat << std::flush;
    };
  const sph::SphFootingResult result = sph::run_sph_strip_footing(study_case, water.field_if_wet(), footing_options);
  if (show_progress) std::cerr << "\n";
  nlohmann::json summary = core::summary_header("footing", study_case.path, study_case.title, study_case.input_json);
  summary["footing"] = sph::footing_summary_json(study_case, result);
  summary["section"] = core::section_json(study_case);
  // footing_curve.csv holds the whole curve already (curve_changed).
  core::write_file_atomically(folder / "summary.json", summary.dump(2) + "\n");
  if (run.figure) core::draw_figure("plot_footing.py", folder, !run.progress);
  return summary;
}

}  // namespace slopelab::coupling
