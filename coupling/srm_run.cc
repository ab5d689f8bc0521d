#include "coupling/srm_run.h"

#include <iomanip>
#include <iostream>
#include <sstream>

#include "core/figures.h"
#include "core/output.h"
#include "core/section_json.h"
#include "coupling/slip_surface_comparison.h"
#include "fem/mpi_session.h"
#include "fem/mechanics/srm_output.h"
#include "fem/mechanics/strength_reduction.h"
#include "sph/output/snapshot_writer.h"
#include "sph/output/srm_output.h"
#include "sph/analyses/strength_reduction.h"
#include "sph/analyses/trial_ranks.h"

namespace slopelab::coupling {

namespace fs = std::filesystem;

namespace {

// The LEM surface the search starts from: the caller's, else a fresh search.
struct LemStart {
  std::optional<lem::CriticalSurface> searched;  // from a fresh search
  const lem::CriticalSurface* critical = nullptr;
  std::string failure;  // why there is none
};

LemStart lem_start(const core::Case& study_case, const core::PorePressureField& water, std::optional<double> time,
                   const lem::CriticalSurface* given) {
  LemStart start;
  if (given && given->fos > 0.0) {
    start.critical = given;
    return start;
  }
  if (!study_case.lem) {
    start.failure = "no [lem] table";
    return start;
  }
  try {
    const lem::LemAnalysisResult result = lem::run_lem_analysis(study_case, water, time);
    if (const lem::CriticalSurface* chosen = bishop_or_first(result.critical)) start.searched = *chosen;
  } catch (const lem::NoAdmissibleCircle& error) {
    start.failure = std::string("the LEM found no slip surface (") + error.what() + ")";
    return start;
  }
  if (start.searched)
    start.critical = &*start.searched;
  else
    start.failure = "the LEM found no slip surface";
  return start;
}

// The progress line of a bracket the case did not give.
std::string starting_bracket_line(const core::SrmSettings& srm) {
  std::ostringstream line;
  line << std::setprecision(4) << "starting bracket [" << srm.bracket.first << ", " << srm.bracket.second
       << "]: " << srm.bracket_source;
  return line.str();
}

}  // namespace

StartedSrm with_starting_bracket(const core::Case& study_case, const core::PorePressureField& water,
                                 std::optional<double> time, const lem::CriticalSurface* lem_critical) {
  StartedSrm start{study_case, std::nullopt};
  core::SrmSettings& srm = *start.study_case.srm;
  if (srm.bracket_given) return start;
  constexpr double width = 1.2;
  LemStart lem = lem_start(study_case, water, time, lem_critical);
  std::ostringstream source;
  if (lem.critical) {
    srm.bracket = {lem.critical->fos / width, lem.critical->fos * width};
    source << "LEM " << lem.critical->method << " FOS " << std::setprecision(4) << lem.critical->fos << " / "
           << width << " and x " << width << " (no srm.bracket)";
  } else {
    source << "the default (no srm.bracket; " << lem.failure << ")";
  }
  srm.bracket_source = source.str();
  start.lem = std::move(lem.searched);
  return start;
}

nlohmann::json run_fem_srm(const core::Case& study_case, const WaterField& water, const fs::path& folder,
                           const RunSettings& run, const lem::CriticalSurface* lem_critical) {
  fs::create_directories(folder);
  fem::SrmOptions srm_options;
  srm_options.vtu_folder = folder;
  // A checkpoint after every trial (each rank its part under mpirun);
  // --resume continues from it (docs/fem-srm.md).
  if (run.checkpoint) srm_options.checkpoint_file = folder / "srm_checkpoint.bin";
  srm_options.resume = run.resume;
  srm_options.nan_injection = run.nan_injection;
  // Under `mpirun -np N` every rank runs the strength reduction on its
  // share of the mesh (fem/mechanics/elastoplastic_distributed.cc) and ends with the
  // same result; rank 0 prints and writes the tables (the VTU files are
  // written by all ranks together).
  const bool output_rank = fem::is_output_rank();
  srm_options.progress = run.progress && output_rank;
  // The trials so far, after every trial: a killed search leaves them readable.
  if (output_rank)
    srm_options.trials_changed = [&folder](const std::vector<fem::SrmTrial>& trials) {
      core::write_file_atomically(folder / "srm_trials.csv", fem::srm_trials_csv(trials));
    };
  const StartedSrm start = with_starting_bracket(study_case, *water, std::nullopt, lem_critical);
  const core::Case& started = start.study_case;
  if (srm_options.progress && !study_case.srm->bracket_given)
    std::cout << "  " << starting_bracket_line(*started.srm) << "\n";
  const fem::SrmResult result = fem::run_strength_reduction(started, *water, srm_options);
  nlohmann::json summary = core::summary_header("srm", study_case.path, study_case.title, study_case.input_json);
  summary["srm"] = fem::srm_summary_json(started, result);
  // The LEM search is serial and only the writing rank reports it: the
  // other ranks skip it rather than each repeating it.
  summary["srm"]["lem_comparison"] =
      output_rank ? compare_slip_line_with_lem(study_case, *water, result.fos, result.slip_line, "fem",
                                                    start.surface(lem_critical))
                  : nlohmann::json{{"status", "compared on MPI rank 0"}};
  summary["section"] = core::section_json(study_case);
  core::CsvTable slip({"x", "y"});
  for (const core::Point& point : result.slip_line) slip.add_row(std::vector<double>{point.x, point.y});
  if (!output_rank) return summary;
  // srm_trials.csv holds every trial already (trials_changed).
  core::write_file_atomically(folder / "slip_line.csv", slip.str());
  core::write_file_atomically(folder / "summary.json", summary.dump(2) + "\n");
  return summary;
}

nlohmann::json run_sph_srm(const core::Case& study_case, const WaterField& water, const fs::path& folder,
                           const RunSettings& run, const lem::CriticalSurface* lem_critical) {
  fs::create_directories(folder);
  sph::SrmOptions srm_options;
  // A checkpoint after the loading and after every round (each rank its
  // part under mpirun); --resume continues from it (docs/sph-srm.md).
  if (run.checkpoint) srm_options.checkpoint_file = folder / "srm_checkpoint.bin";
  srm_options.resume = run.resume;
  srm_options.nan_injection = run.nan_injection;
  // Under `mpirun -np N` every rank runs the strength reduction (the ranks
  // take trials, sph/analyses/trial_ranks.h) and ends with the same result; rank 0
  // prints and writes the files.
  const bool output_rank = sph::world_ranks().rank == 0;
  if (run.progress && output_rank)
    srm_options.progress = [](const std::string& line) { std::cout << "  " << line << std::endl; };
  // The trials so far, after every round: a killed search leaves them readable.
  if (output_rank)
    srm_options.trials_changed = [&folder](const std::vector<sph::SrmTrial>& trials) {
      core::write_file_atomically(folder / "trials.csv", sph::srm_trials_csv(trials));
    };
  const StartedSrm start = with_starting_bracket(study_case, *water, std::nullopt, lem_critical);
  const core::Case& started = start.study_case;
  if (srm_options.progress && !study_case.srm->bracket_given)
    srm_options.progress(starting_bracket_line(*started.srm));
  const sph::SrmResult result = sph::run_strength_reduction(started, water.field_if_wet(), srm_options);
  nlohmann::json summary = core::summary_header("srm", study_case.path, study_case.title, study_case.input_json);
  summary["srm"] = sph::srm_summary_json(started, result);
  if (!study_case.loads.empty())
    summary["srm"]["warnings"].push_back("surface loads are not applied by the SPH strength reduction");
  summary["srm"]["lem_comparison"] =
      output_rank ? compare_slip_line_with_lem(study_case, *water, result.fos, result.slip_band.line, "sph",
                                                    start.surface(lem_critical))
                  : nlohmann::json{{"status", "compared on MPI rank 0"}};  // as in run_fem_srm
  summary["section"] = core::section_json(study_case);
  core::CsvTable slip({"x", "y"});
  for (const core::Point& point : result.slip_band.line) slip.add_row(std::vector<double>{point.x, point.y});
  if (!output_rank) return summary;
  fs::create_directories(folder / "histories");
  for (std::size_t k = 0; k < result.trials.size(); ++k) {
    std::ostringstream name;
    name << "trial_" << std::setw(2) << std::setfill('0') << k + 1 << "_F" << std::fixed << std::setprecision(4)
         << result.trials[k].factor << ".csv";
    core::write_file_atomically(folder / "histories" / name.str(), sph::srm_trial_history_csv(result.trials[k]));
  }
  // trials.csv holds every trial already (trials_changed).
  core::write_file_atomically(folder / "displacement_histories.csv", sph::srm_histories_csv(result));
  core::write_file_atomically(folder / "slip_line.csv", slip.str());
  core::write_file_atomically(folder / "failure_particles.csv", sph::srm_failure_particles_csv(result));
  if (result.failure_field.soil.size() > 0) {
    sph::SnapshotWriter snapshots(folder / "failure_field");
    snapshots.write(result.failure_field.soil, result.failure_field.soil.size(), result.failure_field.time);
  }
  core::write_file_atomically(folder / "summary.json", summary.dump(2) + "\n");
  if (run.figure) core::draw_figure("plot_sph_srm.py", folder, !run.progress);
  return summary;
}

}  // namespace slopelab::coupling
