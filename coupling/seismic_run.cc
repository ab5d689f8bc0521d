#include "coupling/seismic_run.h"

#include "core/figures.h"
#include "core/output.h"
#include "core/section_json.h"
#include "core/units.h"
#include "core/required_tables.h"
#include "coupling/runout_run.h"
#include "sph/output/shaking_output.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace slopelab::coupling {

namespace fs = std::filesystem;

namespace {

std::string motion_csv(const core::GroundMotion& motion, const core::TableMotion& table) {
  std::vector<std::string> header{"time_s", "acceleration_g", "acceleration_m_s2", "velocity_m_s", "displacement_m"};
  if (motion.has_vertical()) header.push_back("vertical_acceleration_g");
  core::CsvTable csv(header);
  for (std::size_t i = 0; i < table.time.size(); ++i) {
    std::vector<double> row{table.time[i], table.acceleration[i] / core::standard_gravity, table.acceleration[i],
                            table.velocity[i], table.displacement[i]};
    if (motion.has_vertical()) row.push_back(motion.vertical[i] / core::standard_gravity);
    csv.add_row(row);
  }
  return csv.str();
}

std::string newmark_csv(const lem::NewmarkResult& block) {
  core::CsvTable csv({"time_s", "driving_acceleration_g", "relative_acceleration_m_s2", "relative_velocity_m_s",
                      "displacement_m"});
  for (std::size_t i = 0; i < block.time.size(); ++i)
    csv.add_row({block.time[i], block.driving_acceleration[i] / core::standard_gravity, block.relative_acceleration[i],
                 block.relative_velocity[i], block.displacement[i]});
  return csv.str();
}

std::string trials_csv(const lem::SeismicAnalysisResult& result) {
  core::CsvTable csv({"method", "coefficient", "fos"});
  for (const lem::MethodSeismicResult& method : result.methods)
    for (const lem::YieldTrial& trial : method.yield.trials)
      csv.add_row(std::vector<std::string>{method.yield.method, std::to_string(trial.coefficient),
                                           std::to_string(trial.fos)});
  return csv.str();
}

}  // namespace

void require_seismic_tables(const core::Case& study_case) {
  if (!study_case.lem && !(study_case.seismic && study_case.seismic->yield_coefficient))
    throw core::missing_table(study_case.path, "lem", "`slopelab seismic`",
                              "a [lem] table with a [lem.search]: the yield acceleration is found by repeating its "
                              "search; or a given seismic.yield_coefficient");
}

SeismicRun run_lem_seismic(const core::Case& study_case, const core::PorePressureField& water, const fs::path& folder,
                           bool quiet) {
  require_seismic_tables(study_case);
  SeismicRun run;
  try {
    run.result = lem::run_seismic_analysis(study_case, water);
  } catch (const lem::NoAdmissibleCircle& error) {
    throw core::CaseError({error.what()});
  }
  nlohmann::json summary = core::summary_header("seismic", study_case.path, study_case.title, study_case.input_json);
  summary["seismic"] = lem::to_json(run.result, study_case);
  summary["section"] = core::section_json(study_case);
  if (study_case.earthquake && run.result.table)
    core::write_file_atomically(folder / "motion.csv", motion_csv(study_case.earthquake->motion, *run.result.table));
  core::write_file_atomically(folder / "yield_trials.csv", trials_csv(run.result));
  for (const lem::MethodSeismicResult& method : run.result.methods)
    for (const lem::PolarityDisplacement& displacement : method.newmark)
      core::write_file_atomically(folder / ("newmark_" + method.yield.method + "_" + displacement.polarity + ".csv"),
                                  newmark_csv(displacement.block));
  core::write_file_atomically(folder / "summary.json", summary.dump(2) + "\n");
  summary["figure_drawn"] = core::draw_figure("plot_seismic.py", folder, quiet) == core::FigureStatus::drawn;
  run.summary = std::move(summary);
  return run;
}

ShakingRun run_sph_seismic(const core::Case& study_case, const fs::path& folder, const RunSettings& run) {
  sph::ShakingOptions options;
  options.snapshot_folder = folder / "snapshots";
  if (run.checkpoint) options.checkpoint_file = folder / "checkpoint.bin";
  options.resume = run.resume;
  options.nan_injection = run.nan_injection;
  const bool show_progress = run.progress && isatty(fileno(stderr));
  if (show_progress) options.progress = print_sph_progress;
  ShakingRun outcome{sph::run_shaking_table(study_case, options), {}};
  if (show_progress) std::cerr << "\n";
  outcome.summary = sph::write_shaking_outputs(study_case, outcome.result, folder, !run.progress);
  return outcome;
}

}  // namespace slopelab::coupling
