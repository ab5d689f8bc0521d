#include "fem/mechanics/strength_reduction.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <deal.II/base/mpi.h>

#include "core/checkpoint.h"
#include "fem/mechanics/checkpoint_part.h"
#include "fem/mechanics/mechanism_refinement.h"
#include "fem/mechanics/slip_line.h"

namespace slopelab::fem {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The upper end of the steepest ground segment: where a slope's crest moves
// most when it fails.
core::Point crest_point(const core::Section& section) {
  const auto& vertices = section.surface().vertices();
  std::size_t steepest = 0;
  double steepest_gradient = -1.0;
  for (std::size_t i = 0; i + 1 < vertices.size(); ++i) {
    const double gradient = std::abs(vertices[i + 1].y - vertices[i].y) / (vertices[i + 1].x - vertices[i].x);
    if (gradient > steepest_gradient) steepest_gradient = gradient, steepest = i;
  }
  const core::Point& a = vertices[steepest];
  const core::Point& b = vertices[steepest + 1];
  return a.y > b.y ? a : b;
}

class TrialRunner {
 public:
  TrialRunner(const core::Case& study_case, const core::PorePressureField& water, const SrmOptions& options)
      : settings_(*study_case.srm), options_(options), crest_(crest_point(study_case.section)) {
    ElastoplasticSetup setup;
    setup.settings = settings_.fem;
    setup.water = &water;
    setup.water_unit_weight = study_case.water.unit_weight;
    setup.time = options.time;
    setup.nan_injection = options.nan_injection;
    setup.verdict_only = true;
    solver_ = std::make_unique<ElastoplasticSolver>(study_case.section, setup);
    section_ = &study_case.section;
  }

  // Gravity from zero stress with the strength reduced by `factor`.
  SrmTrial run_from_zero(double factor) {
    const auto start = Clock::now();
    solver_->reset(factor);
    const LoadPathResult path = solver_->advance({1.0, 0.0}, settings_.fem.load_steps);
    return record(factor, path, start);
  }

  // From the committed equilibrium (the highest stable factor so far) to
  // `factor` by strength reduction at full gravity; sub-steps that converge
  // stay committed (the solver's state is always the highest stable one).
  SrmTrial run_from_committed(double factor) {
    const auto start = Clock::now();
    // Increments of at most max_increment in F; a failure counts only at
    // an increment of at most half the FOS tolerance, so that it is the
    // collapse and not a step too large for Newton.
    const double span = factor - solver_->strength_factor();
    const int n_increments = std::max(1, static_cast<int>(std::ceil(span / max_increment - 1e-9)));
    const LoadPathResult path = solver_->reduce_strength(factor, n_increments, 0.5 * settings_.fos_tolerance);
    SrmTrial trial = record(path.converged ? factor : path.failed_strength_factor, path, start);
    return trial;
  }

  // The committed state as a stable trial at its factor (reached by
  // converged sub-steps of a trial that failed further up).
  SrmTrial committed_as_trial() const {
    SrmTrial trial;
    trial.factor = solver_->strength_factor();
    trial.stable = true;
    trial.gravity_reached = 1.0;
    trial.max_displacement = solver_->max_displacement(false);
    trial.crest_displacement = crest_displacement();
    return trial;
  }

  // The nodal displacement increment of the failed increment (last
  // iterate minus committed): the mechanism whose moving mass the slip
  // surface bounds (fem/mechanics/slip_line.h, extract_sliding_boundary).
  std::vector<FieldSample> failure_motion() const { return magnitudes(solver_->nodal_displacements(true)); }
  // The motion of the last converged increment (at the highest stable F of
  // this trial): the fallback when the failed increment's last iterate,
  // after Newton diverged, is dominated by a local mode and bounds no
  // sliding mass.
  std::vector<FieldSample> last_stable_motion() const {
    return magnitudes(solver_->last_increment_displacements());
  }

  const ElastoplasticSolver& solver() const { return *solver_; }
  // The committed state (the highest stable factor) for a checkpoint.
  void write_state(core::CheckpointWriter& writer) const { solver_->write_state(writer); }
  void read_state(core::CheckpointReader& reader) { solver_->read_state(reader); }
  double committed_factor() const { return solver_->strength_factor(); }
  // Refinement over the mechanism from the committed state (the highest
  // stable factor, whose plastic strain marks the forming slip band).
  std::size_t refine_where_plastic(double fraction) { return solver_->refine_where_plastic(fraction); }
  const core::Point& crest() const { return crest_; }

 private:
  static std::vector<FieldSample> magnitudes(const std::vector<ElastoplasticSolver::NodalDisplacement>& nodes) {
    std::vector<FieldSample> samples;
    for (const auto& node : nodes) samples.push_back({node.point, std::hypot(node.displacement.x, node.displacement.y)});
    return samples;
  }

  SrmTrial record(double factor, const LoadPathResult& path, Clock::time_point start) const {
    SrmTrial trial;
    trial.factor = factor;
    trial.stable = path.converged;
    trial.increments = path.n_increments;
    trial.cutbacks = path.n_cutbacks;
    trial.iterations = path.n_iterations;
    trial.gravity_reached = path.reached.gravity;
    trial.failure = path.failure;
    if (!path.increments.empty()) trial.last_residuals = path.increments.back().residual_history;
    for (const IncrementLog& increment : path.increments)
      trial.path.push_back({increment.strength_factor, increment.converged, increment.iterations});
    trial.max_displacement = solver_->max_displacement(!trial.stable);
    trial.crest_displacement = trial.stable ? crest_displacement() : std::nan("");
    trial.elapsed_s = seconds_since(start);
    return trial;
  }

  // At a point just inside the soil below the crest, committed state.
  double crest_displacement() const {
    const core::Point inside{crest_.x, crest_.y - 1e-3 * settings_.fem.mesh_size};
    const core::Point u = solver_->displacement_at(inside);
    return std::hypot(u.x, u.y);
  }

  static constexpr double max_increment = 0.1;  // of F per strength increment
  const core::SrmSettings& settings_;
  const SrmOptions& options_;
  core::Point crest_;
  const core::Section* section_ = nullptr;
  std::unique_ptr<ElastoplasticSolver> solver_;
};

}  // namespace

namespace {

// Marks an FE strength-reduction checkpoint.
constexpr core::CheckpointFormat fe_srm_checkpoint_format{"slopelab FE strength reduction checkpoint\n", 2,
                                                          "slopelab FE strength reduction checkpoint"};

void put_trial(core::CheckpointWriter& writer, const SrmTrial& trial) {
  for (double value : {trial.factor, trial.max_displacement, trial.crest_displacement, trial.gravity_reached,
                       trial.elapsed_s})
    writer.put(value);
  writer.put<std::uint8_t>(trial.stable);
  for (int value : {trial.increments, trial.cutbacks, trial.iterations}) writer.put<std::int32_t>(value);
  writer.put_string(trial.failure);
  writer.put_vector(trial.last_residuals);
  writer.put_vector(trial.path);
}

SrmTrial get_trial(core::CheckpointReader& reader) {
  SrmTrial trial;
  for (double* value : {&trial.factor, &trial.max_displacement, &trial.crest_displacement, &trial.gravity_reached,
                        &trial.elapsed_s})
    *value = reader.get<double>();
  trial.stable = reader.get<std::uint8_t>() != 0;
  for (int* value : {&trial.increments, &trial.cutbacks, &trial.iterations}) *value = reader.get<std::int32_t>();
  trial.failure = reader.get_string();
  trial.last_residuals = reader.get_vector<double>();
  trial.path = reader.get_vector<SrmTrial::Increment>();
  return trial;
}

// The search's state between trials: the bracket, the trials and the
// failure fields so far (the slip line is drawn from them at the end).
struct SearchState {
  double stable = 0.0, failing = 0.0, low = 0.0, high = 0.0;
  SrmTrial highest_stable, lowest_failing;
  std::vector<FieldSample> failure_field, last_stable_field;
};

// One search for the FOS on the runner's mesh (run_strength_reduction runs
// one per mesh pass): the bracket's lower end from zero stress, then the
// upper end and bisection from the committed equilibrium, then the checks
// of the result and the slip line, into `result`.
class FactorOfSafetySearch {
 public:
  FactorOfSafetySearch(const core::Case& study_case, TrialRunner& runner, const SrmOptions& options, SrmResult& result)
      : study_case_(study_case),
        settings_(*study_case.srm),
        runner_(runner),
        options_(options),
        result_(result),
        checkpoint_(checkpoint_part(options.checkpoint_file, options.resume, runner.solver().n_ranks())) {}

  void run(std::pair<double, double> bracket) {
    result_.trials.clear();
    result_.warnings.clear();
    result_.slip_line_source = SrmResult{}.slip_line_source;
    if (checkpoint_.resuming) {
      read_checkpoint();
    } else {
      find_lower_end(bracket);
      write_checkpoint();
    }
    close_bracket();
    result_.stable_factor = state_.stable;
    result_.failing_factor = state_.failing;
    result_.fos = 0.5 * (state_.stable + state_.failing);
    check_displacement_jump();
    draw_slip_line();
    for (const SrmTrial& trial : result_.trials) result_.newton_iterations += trial.iterations;
  }

 private:
  // The lower end: gravity from zero stress at F_low, F_low / 1.5, … until
  // stable.
  void find_lower_end(std::pair<double, double> bracket) {
    state_.low = bracket.first, state_.high = bracket.second;
    for (;;) {
      check_budget();
      if (account(runner_.run_from_zero(state_.low))) break;
      state_.high = state_.low;
      state_.low /= 1.5;
    }
  }

  // Every further trial starts from the equilibrium of the highest stable
  // factor, which the solver holds: the upper end (F_high, × 1.5 while
  // stable), then bisection until the bracket is narrower than the
  // tolerance. A trial whose first increment fails is cut back; converged
  // sub-steps raise the stable end, and the factor of the increment that
  // fails at the smallest size is the failing end.
  void close_bracket() {
    double& stable = state_.stable;
    double& failing = state_.failing;
    while (failing == 0.0 || failing - stable > settings_.fos_tolerance) {
      check_budget();
      const double target = failing == 0.0 ? (state_.high > stable ? state_.high : 1.5 * stable)
                                           : 0.5 * (stable + failing);
      const double before = runner_.committed_factor();
      SrmTrial trial = runner_.run_from_committed(target);
      if (!trial.stable && runner_.committed_factor() > before) {
        account(runner_.committed_as_trial());
        check_budget();
      }
      account(std::move(trial));
      if (failing == 0.0) state_.high = 1.5 * stable;
      write_checkpoint();
    }
  }

  // Logs a trial and moves the bracket; true when stable.
  bool account(SrmTrial trial) {
    if (options_.progress) print(trial);
    if (trial.stable && trial.factor > state_.stable) {
      state_.stable = trial.factor;
      state_.highest_stable = trial;
      if (options_.vtu_folder) runner_.solver().write_vtu(*options_.vtu_folder / "srm_stable.vtu", false);
    }
    if (!trial.stable && (state_.failing == 0.0 || trial.factor < state_.failing)) {
      state_.failing = trial.factor;
      state_.lowest_failing = trial;
      state_.failure_field = runner_.failure_motion();
      state_.last_stable_field = runner_.last_stable_motion();
      if (options_.vtu_folder) runner_.solver().write_vtu(*options_.vtu_folder / "srm_failure.vtu", true);
    }
    result_.trials.push_back(trial);
    if (options_.trials_changed) options_.trials_changed(result_.trials);
    return trial.stable;
  }

  static void print(const SrmTrial& trial) {
    std::cout << "  trial F = " << std::fixed << std::setprecision(4) << trial.factor << "  "
              << (trial.stable ? "stable " : "FAILS  ") << std::setw(4) << trial.iterations << " iterations, "
              << std::setw(2) << trial.cutbacks << " cut-backs, max |u| " << std::scientific << std::setprecision(3)
              << trial.max_displacement << " m, " << std::fixed << std::setprecision(2) << trial.elapsed_s << " s\n"
              << std::defaultfloat;
    if (trial.path.size() > 1) {
      // F(iterations) per increment, × for one that did not converge.
      std::cout << "    increments:";
      for (const SrmTrial::Increment& increment : trial.path)
        std::cout << " " << std::fixed << std::setprecision(4) << increment.factor << (increment.converged ? "" : "x")
                  << "(" << increment.iterations << ")";
      std::cout << std::defaultfloat << "\n";
    }
    if (!trial.stable && !trial.last_residuals.empty()) {
      std::cout << "    last increment, relative residual per iteration:";
      for (double r : trial.last_residuals) std::cout << " " << std::setprecision(2) << r;
      std::cout << std::defaultfloat << "\n";
    }
  }

  void check_budget() const {
    if (static_cast<int>(result_.trials.size()) >= settings_.max_trials)
      throw StrengthReductionFailure("strength reduction: no FOS within srm.max_trials = " +
                                     std::to_string(settings_.max_trials) + " trial factors (last bracket [" +
                                     std::to_string(state_.stable) + ", " + std::to_string(state_.failing) + "])");
  }

  // Cross-check: near collapse the crest displacement of the stable trials
  // grows sharply (Griffiths & Lane 1999 Fig. 6): the highest stable trial
  // against the lowest stable one.
  void check_displacement_jump() {
    const SrmTrial* lowest_stable = nullptr;
    for (const SrmTrial& trial : result_.trials)
      if (trial.stable && (!lowest_stable || trial.factor < lowest_stable->factor)) lowest_stable = &trial;
    result_.displacement_jump = lowest_stable && lowest_stable->crest_displacement > 0.0
                                    ? state_.highest_stable.crest_displacement / lowest_stable->crest_displacement
                                    : std::nan("");
    if (result_.displacement_jump > 1.5) return;
    std::ostringstream note;
    note << "the crest of the highest stable trial (F = " << state_.stable << ") moved only "
         << result_.displacement_jump << " times as much as at F = " << (lowest_stable ? lowest_stable->factor : 0.0)
         << ": no displacement jump before the non-convergence, which may be numerical (check "
            "srm.fem.max_iterations, newton_tolerance and the mesh)";
    result_.warnings.push_back(note.str());
  }

  // The mass that moves in the failed increment (Griffiths & Lane 1999,
  // Fig. 6); if that iterate, after Newton diverged, bounds no sliding mass,
  // the motion of the last converged increment before it.
  void draw_slip_line() {
    result_.slip_line = extract_sliding_boundary(study_case_.section, state_.failure_field);
    if (result_.slip_line.size() >= 2) return;
    result_.slip_line = extract_sliding_boundary(study_case_.section, state_.last_stable_field);
    if (result_.slip_line.size() >= 2)
      result_.slip_line_source = "the last converged increment (the failed increment's iterate bounds no sliding mass)";
  }

  // Checkpoints of this rank: the case checksum, the search state, the
  // trials so far and the solver's committed state (the highest stable
  // factor's equilibrium, from which every further trial starts).
  void write_checkpoint() {
    if (!checkpoint_.enabled()) return;
    core::CheckpointWriter writer;
    writer.put<std::uint64_t>(core::case_fingerprint(study_case_.input_json));
    for (double value : {state_.stable, state_.failing, state_.low, state_.high}) writer.put(value);
    put_trial(writer, state_.highest_stable);
    put_trial(writer, state_.lowest_failing);
    writer.put_vector(state_.failure_field);
    writer.put_vector(state_.last_stable_field);
    writer.put<std::uint64_t>(result_.trials.size());
    for (const SrmTrial& trial : result_.trials) put_trial(writer, trial);
    runner_.write_state(writer);
    core::write_checkpoint_file(checkpoint_.path, writer, fe_srm_checkpoint_format);
    ++result_.checkpoints_written;
    if (options_.stop_after_checkpoints > 0 && result_.checkpoints_written >= options_.stop_after_checkpoints)
      throw core::CheckpointInterrupted("stopped after checkpoint " + std::to_string(result_.checkpoints_written) +
                                        " (" + std::to_string(result_.trials.size()) + " trials)");
  }

  void read_checkpoint() {
    core::CheckpointReader reader = core::read_checkpoint_file(checkpoint_.path, fe_srm_checkpoint_format);
    try {
      if (reader.get<std::uint64_t>() != core::case_fingerprint(study_case_.input_json))
        throw core::CheckpointError("it was written for another case or other [srm] settings");
      for (double* value : {&state_.stable, &state_.failing, &state_.low, &state_.high}) *value = reader.get<double>();
      state_.highest_stable = get_trial(reader);
      state_.lowest_failing = get_trial(reader);
      state_.failure_field = reader.get_vector<FieldSample>();
      state_.last_stable_field = reader.get_vector<FieldSample>();
      result_.trials.resize(reader.get_count(sizeof(double)));
      for (SrmTrial& trial : result_.trials) trial = get_trial(reader);
      runner_.read_state(reader);
      if (!reader.at_end()) throw core::CheckpointError("trailing data");
      if (!(state_.stable > 0.0)) throw core::CheckpointError("no stable trial");
    } catch (const core::CheckpointError& error) {
      throw core::CheckpointError("cannot resume from " + checkpoint_.path.string() + ": " + error.what());
    }
    result_.resumed_trials = static_cast<int>(result_.trials.size());
    if (options_.trials_changed) options_.trials_changed(result_.trials);
  }

  const core::Case& study_case_;
  const core::SrmSettings& settings_;
  TrialRunner& runner_;
  const SrmOptions& options_;
  SrmResult& result_;
  const CheckpointPart checkpoint_;
  SearchState state_;
};

}  // namespace

SrmResult run_strength_reduction(const core::Case& study_case, const core::PorePressureField& water,
                                 const SrmOptions& options) {
  const auto start = Clock::now();
  const core::SrmSettings& settings = *study_case.srm;
  // The refinement passes search again on each mesh: not checkpointed.
  if (options.resume && settings.fem.adaptive_refinements > 0)
    throw core::CaseError({study_case.path + ":" + std::to_string(std::max(1, settings.source_line)) +
                           ":1: srm.fem.adaptive_refinements: a strength reduction with refinement passes over the "
                           "mechanism is not checkpointed (expected adaptive_refinements = 0 to resume, or no "
                           "--resume)"});
  SrmOptions search_options = options;
  if (settings.fem.adaptive_refinements > 0) search_options.checkpoint_file.clear();
  TrialRunner runner(study_case, water, options);
  SrmResult result;
  result.crest = runner.crest();
  result.n_mpi_ranks = runner.solver().n_ranks();
  std::pair<double, double> bracket = settings.bracket;
  const auto run_pass = [&](int pass, std::size_t cells_split) {
    const auto pass_start = Clock::now();
    result.n_cells = runner.solver().n_cells();
    result.n_dofs = runner.solver().n_dofs();
    if (options.progress)
      std::cout << "  FE strength reduction" << (pass > 0 ? ", refinement pass " + std::to_string(pass) : std::string())
                << ": " << result.n_cells << " cells, " << result.n_dofs << " DOFs, " << settings.fem.model
                << ", degree " << settings.fem.degree
                << (result.n_mpi_ranks > 1 ? ", " + std::to_string(result.n_mpi_ranks) + " MPI ranks" : "") << "\n";
    // A finer mesh gives a FOS a little lower (a lower limit load) as a
    // rule; the search moves either end if it is not.
    if (pass > 0) bracket = {result.stable_factor / 1.05, result.failing_factor};
    const int iterations_before = result.newton_iterations;
    FactorOfSafetySearch(study_case, runner, search_options, result).run(bracket);
    result.mesh_passes.push_back({result.n_cells, result.n_dofs, cells_split, result.fos, result.stable_factor,
                                  result.failing_factor, result.newton_iterations - iterations_before,
                                  seconds_since(pass_start)});
    if (options.progress && settings.fem.adaptive_refinements > 0)
      std::cout << "  pass " << pass << ": FOS = " << std::setprecision(4) << result.fos << "\n" << std::defaultfloat;
  };
  repeat_on_refined_meshes(settings.fem, result.warnings, run_pass,
                           [&](double fraction) { return runner.refine_where_plastic(fraction); });
  result.linear_solver = runner.solver().linear_solver_statistics();
  result.elapsed_s = seconds_since(start);
  return result;
}

}  // namespace slopelab::fem
