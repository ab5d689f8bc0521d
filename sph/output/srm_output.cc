#include "sph/output/srm_output.h"

#include <algorithm>
#include <sstream>
#include <string>

#include "core/output.h"

namespace slopelab::sph {

namespace {
nlohmann::json point_json(const core::Point& point) { return nlohmann::json::array({point.x, point.y}); }

std::string criterion_text(const TrialCriterion& c) {
  std::ostringstream text;
  text << "d(t) = largest displacement of the monitored points; rate = (d(t) - d(t - w)) / w, w = " << c.window
       << " s; failed if d > failure_displacement H = " << c.failure_displacement * c.height
       << " m (at any time); after settling_time = " << c.settling_time
       << " s: converged if rate < rate_tolerance H = " << c.rate_tolerance * c.height
       << " m/s and not above the previous window's rate at " << c.confirmations
       << " consecutive samples; at max_time = " << c.max_time
       << " s: failed if not decelerating, else converged (an accelerating rate alone is not a failure)";
  return text.str();
}

}  // namespace

std::string srm_trials_csv(std::vector<SrmTrial> trials) {
  std::sort(trials.begin(), trials.end(), [](const auto& a, const auto& b) { return a.factor < b.factor; });
  core::CsvTable table({"strength_factor", "converged", "decision_time_s", "final_max_displacement_m",
                        "final_monitored_displacement_m", "steps", "elapsed_s"});
  for (const SrmTrial& trial : trials)
    table.add_row(std::vector<double>{trial.factor, trial.verdict == TrialClass::converged ? 1.0 : 0.0,
                                      trial.decision_time, trial.final_max_displacement,
                                      trial.final_monitored_displacement, static_cast<double>(trial.steps),
                                      trial.elapsed_s});
  return table.str();
}

// Every trial's displacement–time curve in one long table (as Fig. 3b of the Kyoto slope paper).
std::string srm_histories_csv(const SrmResult& result) {
  core::CsvTable table({"trial", "strength_factor", "converged", "time_s", "monitored_displacement_m",
                        "max_displacement_m"});
  for (std::size_t k = 0; k < result.trials.size(); ++k) {
    const SrmTrial& trial = result.trials[k];
    for (const DisplacementSample& row : trial.history)
      table.add_row(std::vector<double>{static_cast<double>(k + 1), trial.factor,
                                        trial.verdict == TrialClass::converged ? 1.0 : 0.0, row.time,
                                        row.monitored_displacement, row.max_displacement});
  }
  return table.str();
}

std::string srm_trial_history_csv(const SrmTrial& trial) {
  core::CsvTable table({"time_s", "monitored_displacement_m", "max_displacement_m"});
  for (const DisplacementSample& row : trial.history)
    table.add_row(std::vector<double>{row.time, row.monitored_displacement, row.max_displacement});
  return table.str();
}

// The failed trial's particles: initial (trial start) and final positions,
// displacement and accumulated plastic shear strain (the figure's field).
std::string srm_failure_particles_csv(const SrmResult& result) {
  core::CsvTable table({"x0", "y0", "x", "y", "displacement_m", "plastic_shear_strain", "material"});
  const Particles<2>& soil = result.failure_field.soil;
  for (std::size_t i = 0; i < soil.size(); ++i)
    table.add_row(std::vector<double>{soil.initial_position[i][0], soil.initial_position[i][1], soil.position[i][0],
                                      soil.position[i][1], (soil.position[i] - soil.initial_position[i]).norm(),
                                      soil.plastic_shear_strain[i], static_cast<double>(soil.material[i])});
  return table.str();
}

nlohmann::json srm_summary_json(const core::Case& study_case, const SrmResult& result) {
  const core::SrmSettings& settings = *study_case.srm;
  nlohmann::json trials = nlohmann::json::array();
  for (const SrmTrial& trial : result.trials)
    trials.push_back({{"factor", trial.factor},
                      {"verdict", to_string(trial.verdict)},
                      {"reason", trial.reason},
                      {"decision_time", trial.decision_time},
                      {"final_max_displacement", trial.final_max_displacement},
                      {"final_monitored_displacement", trial.final_monitored_displacement},
                      {"steps", trial.steps},
                      {"elapsed_s", trial.elapsed_s}});
  nlohmann::json slip = nlohmann::json::array();
  for (const core::Point& point : result.slip_band.line) slip.push_back(point_json(point));
  nlohmann::json monitored = nlohmann::json::array();
  for (const core::Point& point : result.monitored_points) monitored.push_back(point_json(point));
  const TrialCriterion& c = result.criterion;
  // Over the trials this run ran (not those resumed from a checkpoint).
  double trial_particle_steps = 0.0;
  for (std::size_t k = static_cast<std::size_t>(result.resumed_trials); k < result.trials.size(); ++k)
    trial_particle_steps += static_cast<double>(result.n_particles) * static_cast<double>(result.trials[k].steps);
  const double trial_steps_per_second =
      result.trials_elapsed_s > 0.0 ? trial_particle_steps / result.trials_elapsed_s : 0.0;
  return {{"solver", "sph"},
          {"fos", result.fos},
          {"stable_factor", result.stable_factor},
          {"failing_factor", result.failing_factor},
          {"bracket", {result.stable_factor, result.failing_factor}},
          {"start_bracket", {settings.bracket.first, settings.bracket.second}},
          {"start_bracket_source", settings.bracket_source},
          {"fos_tolerance", settings.fos_tolerance},
          {"failure_criterion", criterion_text(c)},
          {"criterion",
           {{"settling_time", c.settling_time},
            {"window", c.window},
            {"rate_tolerance", c.rate_tolerance},
            {"failure_displacement", c.failure_displacement},
            {"confirmations", c.confirmations},
            {"max_time", c.max_time},
            {"slope_height", c.height},
            {"damping", result.damping},
            {"monitored_points", monitored}}},
          {"water_time", result.water_time},
          {"trials", trials},
          {"slip_line", slip},
          {"slip_line_source",
           "ridge of the accumulated plastic shear strain of the failed trial F = " +
               std::to_string(result.failure_field.factor) + " (initial positions), peak strain " +
               std::to_string(result.slip_band.peak_strain)},
          {"particles", result.n_particles},
          {"boundary_particles", result.n_boundary_particles},
          {"dx", result.dx},
          {"smoothing_length", result.smoothing_length},
          {"time_step", result.time_step},
          {"sound_speed", result.sound_speed},
          {"gravity_loading",
           {{"time", result.loading.time},
            {"steps", result.loading.steps},
            {"at_rest", result.loading.at_rest},
            {"elapsed_s", result.loading_elapsed_s}}},
          {"parallel_trials", result.parallel_trials},
          {"threads", result.threads},
          {"mpi_ranks", result.mpi_ranks},
          {"particle_steps", result.particle_steps},
          {"trial_particle_steps_per_second", trial_steps_per_second},
          {"trials_elapsed_s", result.trials_elapsed_s},
          {"warnings", result.warnings},
          {"checkpoints_written", result.checkpoints_written},
          {"resumed", result.resumed},
          {"resumed_trials", result.resumed_trials},
          {"elapsed_s", result.elapsed_s}};
}

}  // namespace slopelab::sph
