#include "coupling/seepage_run.h"

#include "core/figures.h"
#include "core/output.h"
#include "core/section_json.h"
#include "fem/seepage/seepage_grid.h"

namespace slopelab::coupling {

namespace fs = std::filesystem;

SeepageRun run_seepage(const core::Case& study_case, const fs::path& folder, const RunSettings& run) {
  fs::create_directories(folder);
  fem::SeepageRunOptions run_options;
  run_options.vtu_folder = folder;
  run_options.progress = run.progress;
  run_options.nan_injection = run.nan_injection;
  SeepageRun seepage{fem::run_seepage_analysis(study_case, run_options), {}};
  const fem::SeepageAnalysisResult& result = seepage.result;
  nlohmann::json& summary = seepage.summary;
  summary = fem::write_seepage_outputs(study_case, result, folder);
  // A run that stopped (no convergence at min_step) has results up to there
  // only: the summary says so at its top, as every failed run's does.
  if (result.failure) {
    summary["status"] = "failed";
    summary["error"] = *result.failure;
  }
  if (!fem::is_output_rank()) return seepage;  // rank 0 writes the shared files
  summary["section"] = core::section_json(study_case);
  if (result.field && !result.output_times.empty())
    core::write_file_atomically(folder / "seepage_grid.json", fem::seepage_grid_json(result, study_case).dump() + "\n");
  summary["figure_drawn"] =
      core::draw_figure("plot_seepage.py", folder, !run.progress) == core::FigureStatus::drawn;
  core::write_file_atomically(folder / "summary.json", summary.dump(2) + "\n");
  return seepage;
}

}  // namespace slopelab::coupling
