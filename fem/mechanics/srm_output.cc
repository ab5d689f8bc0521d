#include "fem/mechanics/srm_output.h"

#include <algorithm>
#include <sstream>
#include <string>

#include "core/output.h"
#include "fem/mechanics/increment_verdict.h"

namespace slopelab::fem {

namespace {
nlohmann::json point_json(const core::Point& point) { return nlohmann::json::array({point.x, point.y}); }

// When a trial fails, in the words of summary.json.
std::string failure_criterion(const core::SrmSettings& settings) {
  std::ostringstream text;
  text << "Newton non-convergence within srm.fem.max_iterations = " << settings.fem.max_iterations
       << " (or sooner, once the increment's motion has grown by a factor " << runaway_growth << " at each of "
       << runaway_iterations << " iterations with the residual above " << runaway_residual_factor
       << " x srm.fem.newton_tolerance: running away) at the smallest increment: a strength increment of at most "
          "srm.fos_tolerance / 2 for the trials continued from the highest stable factor; for the trials under "
          "gravity from zero stress that find the lower bracket end, the smallest gravity increment ("
       << settings.fem.max_cutbacks << " cut-backs of " << settings.fem.load_steps << " increments)";
  return text.str();
}
}  // namespace

// F – displacement curve: one row per trial, sorted by F.
std::string srm_trials_csv(std::vector<SrmTrial> trials) {
  std::sort(trials.begin(), trials.end(), [](const auto& a, const auto& b) { return a.factor < b.factor; });
  core::CsvTable table({"strength_factor", "stable", "gravity_reached", "increments", "cutbacks",
                        "newton_iterations", "max_displacement_m", "crest_displacement_m", "elapsed_s"});
  for (const SrmTrial& trial : trials)
    table.add_row(std::vector<double>{trial.factor, trial.stable ? 1.0 : 0.0, trial.gravity_reached,
                                      static_cast<double>(trial.increments), static_cast<double>(trial.cutbacks),
                                      static_cast<double>(trial.iterations), trial.max_displacement,
                                      trial.crest_displacement, trial.elapsed_s});
  return table.str();
}

nlohmann::json srm_summary_json(const core::Case& study_case, const SrmResult& result) {
  const core::SrmSettings& settings = *study_case.srm;
  nlohmann::json trials = nlohmann::json::array();
  for (const SrmTrial& trial : result.trials) {
    nlohmann::json row{{"factor", trial.factor},
                       {"verdict", trial.stable ? "stable" : "fails"},
                       {"increments", trial.increments},
                       {"cutbacks", trial.cutbacks},
                       {"iterations", trial.iterations},
                       {"gravity_reached", trial.gravity_reached},
                       {"max_displacement", trial.max_displacement},
                       {"elapsed_s", trial.elapsed_s}};
    if (trial.stable) row["crest_displacement"] = trial.crest_displacement;
    if (!trial.failure.empty()) row["failure"] = trial.failure;
    trials.push_back(row);
  }
  nlohmann::json slip = nlohmann::json::array();
  for (const core::Point& point : result.slip_line) slip.push_back(point_json(point));
  nlohmann::json summary{{"solver", "fem"},
          {"fos", result.fos},
          {"stable_factor", result.stable_factor},
          {"failing_factor", result.failing_factor},
          {"fos_tolerance", settings.fos_tolerance},
          {"start_bracket", {settings.bracket.first, settings.bracket.second}},
          {"start_bracket_source", settings.bracket_source},
          {"failure_criterion", failure_criterion(settings)},
          {"displacement_jump", result.displacement_jump},
          {"crest", point_json(result.crest)},
          {"model", settings.fem.model},
          {"degree", settings.fem.degree},
          {"element", settings.fem.element},
          {"integration", settings.fem.integration},
          {"mesh_size", settings.fem.mesh_size},
          {"n_cells", result.n_cells},
          {"n_dofs", result.n_dofs},
          {"checkpoints_written", result.checkpoints_written},
          {"resumed_trials", result.resumed_trials},
          {"newton_iterations", result.newton_iterations},
          {"linear_solver", {{"method", result.linear_solver.method}, {"lu_factorisations", result.linear_solver.factorisations}}},
          {"mpi_ranks", result.n_mpi_ranks},
          {"trials", trials},
          {"slip_line", slip},
          {"slip_line_source", result.slip_line_source},
          {"warnings", result.warnings},
          {"elapsed_s", result.elapsed_s}};
  if (settings.fem.adaptive_refinements > 0) {
    // The refinement over the mechanism: the FOS on each mesh (a mesh study).
    nlohmann::json passes = nlohmann::json::array();
    for (const SrmMeshPass& pass : result.mesh_passes)
      passes.push_back({{"n_cells", pass.n_cells},
                        {"n_dofs", pass.n_dofs},
                        {"cells_split", pass.cells_split},
                        {"fos", pass.fos},
                        {"stable_factor", pass.stable_factor},
                        {"failing_factor", pass.failing_factor},
                        {"newton_iterations", pass.newton_iterations},
                        {"elapsed_s", pass.elapsed_s}});
    summary["adaptive_refinements"] = settings.fem.adaptive_refinements;
    summary["adaptive_fraction"] = settings.fem.adaptive_fraction;
    summary["mesh_passes"] = passes;
  }
  return summary;
}

}  // namespace slopelab::fem
