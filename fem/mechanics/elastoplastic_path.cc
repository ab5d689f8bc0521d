// The load path of the elasto-plastic analysis (fem/mechanics/elastoplastic_impl.h):
// increments with cut-backs, Newton's method with a backtracking line
// search in each, strength reduction — the algorithm of the header comment
// of fem/mechanics/elastoplastic_solver.cc, for the serial and the distributed
// discretisation alike.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "fem/mechanics/elastoplastic_impl.h"
#include "fem/mechanics/elastoplastic_kernel.h"
#include "fem/mechanics/increment_verdict.h"

namespace slopelab::fem {

void ElastoplasticSolver::Impl::build_models(double strength_factor) {
  model_factor = strength_factor;
  layer_models = build_layer_models(section, setup.settings.model, strength_factor);
  elastic_matrix_current = false;
}

namespace {

// The give-up test of solve_increment for halvable increments. (A test on
// the contraction rate as well — give up when the last four iterations'
// rate would not reach the tolerance within max_iterations — was measured
// and dropped: near collapse the residual hovers just above the tolerance
// for several iterations and then converges, and giving up there moved the
// Griffiths & Lane FOS at 1 m from 1.367 to 1.355.)
bool hopeless(const std::vector<double>& history, double tolerance) { return history.back() >= 100.0 * tolerance; }

// The mechanism test of solve_increment: the relative residual at least 0.5
// for the last three iterations, after the fifth.
bool diverged(const std::vector<double>& history) {
  constexpr std::size_t first = 5, span = 3;
  if (history.size() < first + span + 1) return false;
  for (std::size_t k = history.size() - span; k < history.size(); ++k)
    if (history[k] < 0.5) return false;
  return true;
}

// Whether the next elastic-stiffness iteration of the increment starts the
// Anderson history afresh: at its first, and when the last anderson_depth
// iterations gained less than 5 % on the best residual before them
// (restarted Anderson: the method stagnates once the new step lies in the
// span of the stored differences, as where points keep changing zone).
bool restart_anderson(const IncrementLog& log, unsigned anderson_depth) {
  const auto depth = static_cast<std::ptrdiff_t>(anderson_depth);
  const auto& history = log.residual_history;
  if (log.elastic_iterations == 0) return true;
  if (log.elastic_iterations < depth || static_cast<std::ptrdiff_t>(history.size()) <= depth) return false;
  const double before = *std::min_element(history.begin(), history.end() - depth);
  const double recent = *std::min_element(history.end() - depth, history.end());
  return recent > 0.95 * before;
}

}  // namespace

// give_up_after > 0: an increment that may still be halved is abandoned
// after that many iterations when its relative residual is still ≥ 100 ×
// tolerance (hopeless: a halved increment is cheaper than the rest of the
// budget). Every increment, the smallest included, stops when the residual
// has stayed at least half the force scale for three iterations after the
// fifth: the out-of-balance force is as large as the load itself, which is
// a mechanism, not slow convergence (Griffiths & Lane 1999 read the
// non-convergence as collapse). With setup.verdict_only (the strength
// reduction) an increment also stops when its motion runs away
// (fem/mechanics/increment_verdict.h).
//
// The iterations (settings.iteration):
//  - "newton": Newton's method with the consistent tangent and a
//    backtracking line search (newton_iteration);
//  - "elastic-stiffness": the initial-stiffness method (the elastic matrix
//    throughout, as PLAXIS's iterative procedure), Anderson-accelerated
//    (elastic_iteration);
//  - "newton-then-elastic": Newton until one of its steps fails to reduce
//    the residual, then elastic-stiffness iterations for the rest of the
//    increment. Non-associated flow (ψ < φ) on nearly cohesionless soil
//    needs it: there the tangent is unsymmetric and indefinite, and points
//    at the apex (zero stiffness) leave nodes with no stiffness at all, so
//    that Newton steps of metres, even 10⁹ m, were measured on
//    the loose-sand footing benchmark (benchmarks/verification/
//    seed002-loose-sand); the elastic matrix is positive definite, its step
//    always defined and bounded.
void ElastoplasticSolver::Impl::check_committed_state(const LoadState& target) const {
  const std::string bad = non_finite_committed_value();
  if (bad.empty()) return;
  std::ostringstream message;
  message << "FE state not finite after " << committed_increments << " converged increments (committed gravity factor "
          << committed_load.gravity << ", settlement " << committed_load.settlement << " m, strength factor "
          << committed_factor << "; next target gravity " << target.gravity << ", settlement " << target.settlement
          << " m): " << bad;
  throw core::NonFiniteState(message.str());
}

IncrementLog ElastoplasticSolver::Impl::solve_increment(const LoadState& target, int give_up_after) {
  IncrementLog log;
  log.target = target;
  const int max_iterations = setup.settings.max_iterations;
  const double tolerance = setup.settings.newton_tolerance;
  const std::string& method = setup.settings.iteration;
  bool elastic = method == "elastic-stiffness";
  check_committed_state(target);
  restart_from_committed();
  if (footing_active && target.settlement != committed_load.settlement && !footing_predictor(target))
    return log;  // singular tangent
  if (footing_active) set_footing_displacement(target.settlement);
  double norm = assemble_iterate(target.gravity, !elastic);
  for (int iteration = 0;; ++iteration) {
    const double scale = force_scale(target.gravity);
    log.relative_residual = norm / scale;
    log.residual_history.push_back(log.relative_residual);
    if (setup.verdict_only) log.displacement_history.push_back(increment_displacement());
    log.iterations = iteration;
    if (!std::isfinite(norm) || !trial_admissible) return log;
    if (log.relative_residual <= tolerance) {
      log.converged = true;
      return log;
    }
    if (setup.verdict_only && increment_running_away(log, tolerance)) {
      log.running_away = true;
      return log;
    }
    if (iteration == max_iterations) return log;
    if (give_up_after > 0 && iteration >= give_up_after && hopeless(log.residual_history, tolerance)) return log;
    if (diverged(log.residual_history)) return log;
    if (!elastic) {
      const NewtonOutcome outcome = newton_iteration(norm, target.gravity);
      if (outcome == NewtonOutcome::singular && method != "newton-then-elastic") return log;  // a mechanism has formed
      if (outcome == NewtonOutcome::decreased || (outcome == NewtonOutcome::not_decreased && method == "newton"))
        continue;
      // The step is discarded: on with the elastic matrix from the iterate.
      elastic = true;
      norm = assemble_iterate(target.gravity, false);
      if (!elastic_iteration(norm, target.gravity, true)) return log;
    } else {
      if (!elastic_iteration(norm, target.gravity, restart_anderson(log, anderson_depth))) return log;
    }
    ++log.elastic_iterations;
  }
}

// One Newton step from the iterate (−R and the tangent assembled there).
// With Newton's method alone and a step that descends the incremental
// potential (δᵀ K δ > 0, always for associated flow), the step length comes
// from the line search on that potential (potential_line_search). Otherwise
// (non-associated flow with an indefinite tangent, or the step of
// newton-then-elastic, which is discarded when it does not reduce ‖R‖) it is
// a backtracking line search on ‖R‖ (Armijo with c = 1e-4). Without a
// decrease, the best step tried is taken (the residual is only piecewise
// smooth where quadrature points switch between elastic and plastic, so
// no step may decrease it) and the outcome says so. The tangent is
// assembled with the full step only; a shorter step that is taken is
// assembled again with it. `norm` becomes ‖R‖ at the new iterate.
ElastoplasticSolver::Impl::NewtonOutcome ElastoplasticSolver::Impl::newton_iteration(double& norm, double gravity) {
  if (!solve_newton_step()) return NewtonOutcome::singular;
  const double slope_at_start = step_dot_rhs();  // δᵀ K δ
  if (setup.settings.iteration == "newton" && slope_at_start > 0.0)
    return potential_line_search(norm, gravity, slope_at_start);
  double alpha = 1.0, trial_norm = 0.0, best_alpha = 1.0, best_norm = HUGE_VAL;
  bool decreased = false;
  for (int backtrack = 0;; ++backtrack) {
    trial_norm = assemble_trial(alpha, gravity, backtrack == 0);
    const bool admissible = std::isfinite(trial_norm) && trial_admissible;
    if (admissible && trial_norm < best_norm) best_norm = trial_norm, best_alpha = alpha;
    decreased = admissible && trial_norm <= (1.0 - 1e-4 * alpha) * norm;
    if (decreased || backtrack == 4) break;
    alpha *= 0.5;
  }
  if (!decreased && setup.settings.iteration != "newton") return NewtonOutcome::not_decreased;  // not taken
  if (best_alpha != alpha || alpha != 1.0) trial_norm = assemble_trial(best_alpha, gravity, true);
  accept_trial();
  norm = trial_norm;
  return decreased ? NewtonOutcome::decreased : NewtonOutcome::not_decreased;
}

// The line search of nonlinear FE codes (Crisfield 1991, "Non-linear
// Finite Element Analysis of Solids and Structures" vol. 1, §9.3; Matthies
// & Strang 1979): the step length η makes the incremental potential Π
// stationary along the Newton step δ, i.e. drives the slope
//   s(η) = δ · (−R(u + η δ)) = −dΠ(u + η δ)/dη
// towards zero, from s(0) = δᵀ K δ > 0. The slack test |s(η)| ≤ 0.8 s(0)
// accepts a step that removes most of the slope; η = 1 is tried first and
// usually passes. While s stays positive the step is too short and η is
// doubled (up to 4); once s changes sign the root is bracketed and found by
// regula falsi with the Illinois halving (no one-sided stagnation).
//
// Why not backtracking on ‖R‖: for perfect plasticity ‖R‖ is only piecewise
// smooth, and where many points switch return zone (cohesionless soil,
// whose Mohr–Coulomb apex is at zero stress next to the surface) the full
// Newton step raises ‖R‖ and the backtracking settles for steps of 1/16 or
// less, which reduce the residual a few per cent an iteration. Measured on
// footing-ngamma-30-rough as it was (B-bar, 1.5 m, 6 334 DOFs): 5 375
// Newton iterations and 418 s with backtracking, 1 621 and 125 s with this
// search, q_u 293.7 kPa both (docs/fem-srm.md, "Line search on the
// incremental potential").
ElastoplasticSolver::Impl::NewtonOutcome ElastoplasticSolver::Impl::potential_line_search(double& norm,
                                                                                           double gravity,
                                                                                           double slope_at_start) {
  constexpr double slack = 0.8, longest = 4.0;
  constexpr int max_trials = 5;  // after η = 1
  double eta = 1.0;
  double trial_norm = assemble_trial(eta, gravity, true);
  bool matrix_at_eta = true;
  // The bracket: s > 0 at short_eta; s < 0 at long_eta, or no admissible
  // stress there (long_slope NaN).
  double short_eta = 0.0, short_slope = slope_at_start, long_eta = 0.0, long_slope = 0.0;
  bool bracketed = false;
  int last_moved = 0;  // the end the last trial replaced: −1 short, +1 long
  for (int trial = 0;; ++trial) {
    // Inadmissible: ‖R‖ not finite, or a stress update that did not
    // converge (its stress is not on the yield surface, so neither is R).
    const bool admissible = std::isfinite(trial_norm) && trial_admissible;
    const double slope = admissible ? step_dot_rhs() : std::nan("");
    if (admissible && std::abs(slope) <= slack * slope_at_start) break;
    if (admissible && slope > 0.0) {
      if (bracketed && last_moved == -1 && !std::isnan(long_slope)) long_slope *= 0.5;  // Illinois
      short_eta = eta, short_slope = slope, last_moved = -1;
    } else {
      if (bracketed && last_moved == 1) short_slope *= 0.5;
      long_eta = eta, long_slope = slope, last_moved = 1, bracketed = true;
    }
    if (trial == max_trials) break;
    if (!bracketed) {
      if (eta >= longest) break;  // still descending at the longest step: take it
      eta = std::min(longest, 2.0 * eta);
    } else if (std::isnan(long_slope)) {
      eta = 0.5 * (short_eta + long_eta);
    } else {
      const double margin = 0.05 * (long_eta - short_eta);
      eta = std::clamp((short_eta * long_slope - long_eta * short_slope) / (long_slope - short_slope),
                       short_eta + margin, long_eta - margin);
    }
    trial_norm = assemble_trial(eta, gravity, false);
    matrix_at_eta = false;
  }
  const bool last_admissible = std::isfinite(trial_norm) && trial_admissible;
  if (!last_admissible && short_eta > 0.0) eta = short_eta, matrix_at_eta = false;  // the longest admissible step
  if (!matrix_at_eta) trial_norm = assemble_trial(eta, gravity, true);
  accept_trial();
  const bool decreased = std::isfinite(trial_norm) && trial_norm < norm;
  norm = trial_norm;
  return decreased ? NewtonOutcome::decreased : NewtonOutcome::not_decreased;
}

// One elastic-stiffness step from the iterate (−R assembled there):
// Anderson-accelerated, or with `plain` (the first of an increment, or a
// restart) the plain elastic step with the history cleared. An accelerated
// step that more than doubles ‖R‖ is replaced by the plain one: the
// acceleration extrapolates from the last steps, which can overshoot where
// points change zone; the plain step is taken whatever it gives, as in the
// initial-stiffness method. No matrix is assembled. False if K_e is
// singular.
bool ElastoplasticSolver::Impl::elastic_iteration(double& norm, double gravity, bool plain) {
  if (!solve_elastic_step(plain)) return false;
  double trial_norm = assemble_trial(1.0, gravity, false);
  if (!plain && !(std::isfinite(trial_norm) && trial_norm <= 2.0 * norm)) {
    assemble_iterate(gravity, false);
    if (!solve_elastic_step(true)) return false;
    trial_norm = assemble_trial(1.0, gravity, false);
  }
  accept_trial();
  norm = trial_norm;
  return true;
}

// Follows a path from the committed state (fraction 0) to fraction 1 in
// n_increments equal increments, each solved by solve_increment; an
// increment that does not converge is halved, at most max_cutbacks
// times. Commits every converged increment.
// `smallest` (a fraction of the path) overrides the smallest increment
// 1 / (n_increments 2^max_cutbacks) when positive.
LoadPathResult ElastoplasticSolver::Impl::follow_path(int n_increments,
                                                      const std::function<PathPoint(double)>& point_at,
                                                      double smallest, int give_up_after) {
  LoadPathResult result;
  double fraction = 0.0;
  const double initial_step = 1.0 / std::max(1, n_increments);
  double step = initial_step;
  int max_cutbacks = setup.settings.max_cutbacks;
  if (smallest > 0.0) max_cutbacks = std::max(0, static_cast<int>(std::ceil(std::log2(step / smallest) - 1e-9)));
  smallest = step / std::pow(2.0, max_cutbacks);
  // The lowest fraction whose increment failed, and how often (from
  // different starting points). Failing twice makes it likely a real limit
  // and not a step too large for Newton: the path then bisects the gap
  // towards it instead of trying it again after every halving (on Griffiths
  // & Lane at 1.5 m that saved two failing increments of 30 iterations).
  double failed_at = 2.0;
  int failures_there = 0;
  while (fraction < 1.0 - 1e-12) {
    // A grown step does not jump past a known failure.
    double next = std::min({1.0, fraction + step, failed_at});
    if (failures_there >= 2 && next >= failed_at - 1e-12) {
      const double gap = failed_at - fraction;
      next = gap <= smallest * (1.0 + 1e-9) ? failed_at : fraction + std::max(0.5 * gap, smallest);
    }
    const double increment = next - fraction;
    const PathPoint point = point_at(next);
    if (point.strength_factor != model_factor) build_models(point.strength_factor);
    const bool halvable = increment > smallest * (1.0 + 1e-9);
    IncrementLog log = solve_increment(point.load, halvable ? give_up_after : 0);
    log.strength_factor = point.strength_factor;
    result.n_iterations += log.iterations;
    result.n_elastic_iterations += log.elastic_iterations;
    result.increments.push_back(log);
    if (log.converged) {
      commit_iterate();
      committed_load = point.load;
      committed_factor = point.strength_factor;
      if (setup.nan_injection.due(++committed_increments)) poison_committed_state();
      fraction = next;
      ++result.n_increments;
      // A cut-back is for the hard stretch only: after an easy increment
      // the step doubles again, up to the initial one (else a path that
      // once needed small steps crawls the rest of the way).
      step = log.iterations <= easy_increment_iterations ? std::min(initial_step, 2.0 * increment) : increment;
      if (next >= failed_at - 1e-12) failed_at = 2.0, failures_there = 0;
      continue;
    }
    if (!halvable) {
      std::ostringstream why;
      why << "no equilibrium at gravity factor " << point.load.gravity << ", settlement " << point.load.settlement
          << " m, strength factor " << point.strength_factor << ": Newton "
          << (trial_admissible ? "" : "(stress update failed) ") << "did not converge in " << log.iterations
          << " iterations (relative residual " << log.relative_residual
          << (log.running_away ? ", the motion running away" : "") << ") at the smallest increment ("
          << max_cutbacks << " cut-backs)";
      result.failure = why.str();
      result.reached = committed_load;
      result.strength_factor = committed_factor;
      result.failed_strength_factor = point.strength_factor;
      return result;
    }
    if (std::abs(next - failed_at) <= 1e-12)
      ++failures_there;
    else if (next < failed_at)
      failed_at = next, failures_there = 1;
    step = 0.5 * increment;
    ++result.n_cutbacks;
  }
  result.converged = true;
  result.reached = committed_load;
  result.strength_factor = committed_factor;
  return result;
}

LoadPathResult ElastoplasticSolver::Impl::advance(const LoadState& target, int n_increments) {
  if (setup.footing && target.settlement > 0.0 && !footing_active) {
    footing_active = true;
    elastic_matrix_current = false;  // the footing DoFs are constrained from now on
    start_footing();
  }
  const LoadState start = committed_load;
  const double factor = committed_factor;
  return follow_path(n_increments, [&](double t) {
    return PathPoint{{start.gravity + t * (target.gravity - start.gravity),
                      start.settlement + t * (target.settlement - start.settlement)},
                     factor};
  });
}

LoadPathResult ElastoplasticSolver::Impl::reduce_strength(double target_factor, int n_increments,
                                                          double smallest_increment) {
  const LoadState load = committed_load;
  const double start = committed_factor;
  const double span = std::abs(target_factor - start);
  return follow_path(
      n_increments, [&](double t) { return PathPoint{load, start + t * (target_factor - start)}; },
      smallest_increment > 0.0 && span > 0.0 ? smallest_increment / span : 0.0, strength_give_up_after);
}

void ElastoplasticSolver::Impl::reset(double strength_factor) {
  build_models(strength_factor);
  committed_factor = strength_factor;
  footing_active = false;
  footing_force = 0.0;
  clear_state();
  committed_load = {};
}

// Refinement over the mechanism (fem/mechanics/elastoplastic_kernel.h): the
// indicator is ∫ Δε̄^p dΩ of the last committed increment, the collapse
// mechanism; where that increment was elastic, the accumulated ε̄^p. One
// threshold over every rank's cells, so that the same cells are split on
// any number of ranks. Returns the cells split on all ranks: a few more
// than marked where deal.II keeps neighbours within one level.
std::size_t ElastoplasticSolver::Impl::refine_where_plastic(double fraction) {
  const MPI_Comm communicator = mpi_communicator();
  std::vector<double> integrals, every_rank;
  for (const bool last_increment : {true, false}) {
    integrals = plastic_strain_integrals(quadrature_points(), last_increment);
    every_rank.clear();
    for (const std::vector<double>& part : dealii::Utilities::MPI::all_gather(communicator, integrals))
      every_rank.insert(every_rank.end(), part.begin(), part.end());
    if (std::any_of(every_rank.begin(), every_rank.end(), [](double value) { return value > 0.0; })) break;
  }
  const double threshold = refinement_threshold(every_rank, fraction);
  const std::size_t n_marked =
      dealii::Utilities::MPI::sum(flag_plastic_cells(mesh(), integrals, threshold), communicator);
  if (n_marked == 0) return 0;
  const std::size_t n_before = n_cells();
  refine_flagged_cells();
  reset(committed_factor);
  return (n_cells() - n_before) / 3;
}

}  // namespace slopelab::fem
