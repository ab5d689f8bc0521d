// SPH strength reduction: the initial state once, trials restarted from
// the equilibrated particles with reduced strength (core::reduced_strength),
// each classified by sph/analyses/trial_classifier.h, bracketing and bisection of F.
#include "sph/analyses/strength_reduction.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>
#include <thread>

#include "core/time_mapped_pore_pressure.h"
#include "core/required_tables.h"
#include "sph/analyses/checkpoint.h"
#include "sph/analyses/initial_state.h"
#include "sph/analyses/slope_model.h"
#include "sph/numerics/solver.h"
#include "sph/analyses/srm_records.h"
#include "sph/analyses/trial_ranks.h"
#include "sph/analyses/wall_clock.h"

namespace slopelab::sph {

namespace {

// During a strength ramp the models are renewed this often (steps): the
// factor then changes by (F − 1) 10 dt / ramp_time per renewal, a few 1e-3
// of the way for the usual dt and ramp times.
constexpr long ramp_interval = 10;

// The bracket between rounds: the largest converged and smallest failed F
// so far, and the ends still to be tried while either is missing. (Written
// to the checkpoints as it is.)
struct Bracket {
  bool have_converged = false, have_failed = false;
  double stable = 0.0, failing = 0.0;
  double next_low = 0.0, next_high = 0.0;

  bool found() const { return have_converged && have_failed; }
  bool narrower_than(double tolerance) const { return found() && failing - stable <= tolerance; }
};

// What every trial starts from.
struct TrialStart {
  const core::Case* study_case = nullptr;
  Particles<2> soil;      // equilibrated, velocities zero
  Particles<2> boundary;
  SolverSettings<2> settings;
  TrialCriterion criterion;
  double damping = 0.0;
  double ramp_time = 0.0;
  std::vector<std::int64_t> monitored_ids;
};

double monitored_displacement(const SphSolver<2>& solver, const std::vector<std::int64_t>& ids) {
  const auto& p = solver.particles();
  double largest = 0.0;
  for (std::size_t i = 0; i < solver.n_soil(); ++i)
    if (std::find(ids.begin(), ids.end(), p.id[i]) != ids.end())
      largest = std::max(largest, (p.position[i] - p.initial_position[i]).norm());
  return largest;
}

// The equilibrated soil returned onto the reduced yield surface: the
// model's update with zero strain and spin rate applies only its tension
// cracking and stress scaling (sph/models/drucker_prager.h). Plastic strain
// counts from the trial's start.
Particles<2> trial_soil(const TrialStart& start, const std::vector<std::unique_ptr<ConstitutiveModel>>& models) {
  Particles<2> soil = start.soil;
  for (std::size_t i = 0; i < soil.size(); ++i) {
    soil.stress[i] = models[soil.material[i]]->update(soil.stress[i], Tensor::Zero(), Tensor::Zero(), 0.0).stress;
    soil.plastic_shear_strain[i] = 0.0;
  }
  return soil;
}

// The soil at a trial's end (the slip line of a failed one).
TrialField end_field(const SphSolver<2>& solver, double factor) {
  TrialField field;
  field.factor = factor;
  field.time = solver.time();
  field.soil.resize(solver.n_soil());
  for (std::size_t i = 0; i < solver.n_soil(); ++i) field.soil.copy_from(solver.particles(), i, i);
  return field;
}

// A trial's strength factor in time, F(t) = 1 + (F − 1) min(1, t / ramp_time):
// the strength goes down (or up, F < 1) gradually from the equilibrated
// state's; at once without a ramp time.
struct StrengthRamp {
  double factor = 1.0;
  double ramp_time = 0.0;
  double at(double time) const {
    return ramp_time > 0.0 ? 1.0 + (factor - 1.0) * std::min(1.0, time / ramp_time) : factor;
  }
};

// Steps the trial's solver until its classifier is certain, with the models
// of the ramp's factor, sampling the monitored displacement four times per
// window.
void run_until_classified(SphSolver<2>& solver, const TrialStart& start, double factor, SrmTrial& trial) {
  const core::Case& study_case = *start.study_case;
  const StrengthRamp ramp{factor, start.ramp_time};
  TrialClassifier classifier(start.criterion);
  const long sample_steps =
      std::max(1L, static_cast<long>(std::floor(0.25 * start.criterion.window / solver.time_step())));
  auto sample = [&]() {
    DisplacementSample row{solver.time(), monitored_displacement(solver, start.monitored_ids),
                           solver.max_displacement()};
    trial.history.push_back(row);
    return classifier.add(row.time, row.monitored_displacement);
  };
  sample();
  try {
    double applied_factor = ramp.at(0.0);
    long next_renewal = ramp_interval;
    while (classifier.verdict() == TrialClass::undecided) {
      if (applied_factor != factor && solver.steps() >= next_renewal) {
        // Models of the current factor, renewed every ramp_interval steps
        // until the trial's F is reached.
        applied_factor = ramp.at(solver.time());
        solver.set_models(make_section_models(study_case, study_case.sph->model, applied_factor));
        next_renewal = solver.steps() + ramp_interval;
      }
      solver.step();
      if (solver.steps() % sample_steps == 0) sample();
    }
    trial.verdict = classifier.verdict();
    trial.reason = classifier.reason();
  } catch (const core::NonFiniteState& fault) {
    throw core::NonFiniteState("in the strength-reduction trial at F = " + std::to_string(factor) + ": " +
                               fault.what());
  } catch (const NumericalFailure& failure) {
    // The soil ran away faster than the run can follow: a failure (a NaN
    // or an infinity is a fault instead, core::NonFiniteState, above).
    trial.verdict = TrialClass::failed;
    trial.reason = std::string("numerical failure (counted as failed): ") + failure.what();
  }
}

// One trial at factor F; `field` receives the soil at its end.
SrmTrial run_trial(const TrialStart& start, double factor, TrialField& field) {
  const auto wall_start = Clock::now();
  const core::Case& study_case = *start.study_case;
  auto models = make_section_models(study_case, study_case.sph->model, StrengthRamp{factor, start.ramp_time}.at(0.0));
  Particles<2> soil = trial_soil(start, models);
  SphSolver<2> solver(std::move(soil), start.boundary, start.settings, std::move(models));
  solver.restart_from_current_state();
  solver.set_local_damping(start.damping);
  SrmTrial trial;
  trial.factor = factor;
  run_until_classified(solver, start, factor, trial);
  trial.decision_time = solver.time();
  trial.steps = solver.steps();
  trial.final_max_displacement = solver.max_displacement();
  trial.final_monitored_displacement = monitored_displacement(solver, start.monitored_ids);
  field = end_field(solver, factor);
  trial.elapsed_s = seconds_since(wall_start);
  return trial;
}

std::string describe(const SrmTrial& trial) {
  std::ostringstream line;
  line.precision(4);
  line << "trial F = " << trial.factor << ": " << to_string(trial.verdict) << " at t = " << trial.decision_time
       << " s, max displacement " << trial.final_max_displacement << " m, " << trial.steps << " steps in "
       << trial.elapsed_s << " s (" << trial.reason << ")";
  return line.str();
}

// The factors of the next round, `workers` trials at once.
//   Bracket found [stable, failing]: m = min(workers, ⌈gap / tolerance⌉ − 1)
//     points dividing it into m + 1 equal parts (one worker: bisection), so
//     that the last round runs no more trials than the tolerance needs.
//   Otherwise the missing ends (next_low for a converged, next_high for a
//     failed trial), with one worker only the first of them; a spare worker
//     takes the next extension beyond a single missing end, and the rest
//     divide the interval between the bounds known so far.
std::vector<double> next_factors(const Bracket& bracket, double tolerance, int workers) {
  std::vector<double> factors;
  if (bracket.found()) {
    const double gap = bracket.failing - bracket.stable;
    const int needed = std::max(1, static_cast<int>(std::ceil(gap / tolerance - 1e-9)) - 1);
    const int m = std::min(workers, needed);
    for (int k = 1; k <= m; ++k) factors.push_back(bracket.stable + gap * k / (m + 1));
    return factors;
  }
  if (!bracket.have_converged) factors.push_back(bracket.next_low);
  if (!bracket.have_failed) factors.push_back(bracket.next_high);
  if (workers == 1) {
    factors.resize(1);
    return factors;
  }
  if (factors.size() == 1)  // the next extension, in case this one is on the same side
    factors.push_back(bracket.have_converged ? bracket.next_high * 1.5 : bracket.next_low / 1.5);
  const int spare = workers - static_cast<int>(factors.size());
  const double low = bracket.have_converged ? bracket.stable : bracket.next_low;
  const double high = bracket.have_failed ? bracket.failing : bracket.next_high;
  for (int k = 1; k <= spare; ++k) factors.push_back(low + (high - low) * k / (spare + 1));
  return factors;
}

// Runs this rank's trials of a round (trial k on rank k mod ranks.size,
// `local` of them at once in threads) and shares the results among the ranks.
RoundShare run_round(const TrialStart& start, const std::vector<double>& factors, int local,
                     const RankLayout& ranks) {
  RoundShare round;
  round.trials.resize(factors.size());
  round.fields.resize(factors.size());
  std::vector<std::size_t> mine;
  for (std::size_t k = ranks.rank; k < factors.size(); k += ranks.size) mine.push_back(k);
  std::vector<std::exception_ptr> errors(mine.size());
  auto work = [&](std::size_t j) {
    try {
      round.trials[mine[j]] = run_trial(start, factors[mine[j]], round.fields[mine[j]]);
    } catch (...) {
      errors[j] = std::current_exception();
    }
  };
  if (mine.size() == 2 && local == 2) {
    const int threads = omp_get_max_threads();
    std::thread other([&] {
      omp_set_num_threads(1);
      work(1);
    });
    omp_set_num_threads(1);
    work(0);
    other.join();
    omp_set_num_threads(threads);
  } else {
    for (std::size_t j = 0; j < mine.size(); ++j) work(j);
  }
  for (const auto& error : errors) {
    if (!error) continue;
    if (ranks.size == 1) std::rethrow_exception(error);  // the original exception, type and all
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      round.error = e.what();
    } catch (...) {
      round.error = "unknown exception in a strength-reduction trial";
    }
    break;
  }
  share_round(round, ranks);
  return round;
}

// Throws StrengthReductionFailure when the next round would run more than
// srm.max_trials trials in all.
void check_trial_budget(const Bracket& bracket, std::size_t trials, const core::SrmSettings& srm) {
  if (static_cast<int>(trials) <= srm.max_trials) return;
  std::ostringstream message;
  message << "strength reduction: no FOS within srm.max_trials = " << srm.max_trials << " trials (";
  if (!bracket.have_converged) message << "no converged trial down to F = " << bracket.next_low * 1.5;
  else if (!bracket.have_failed) message << "no failed trial up to F = " << bracket.next_high / 1.5;
  else message << "bracket [" << bracket.stable << ", " << bracket.failing << "]";
  message << "; widen srm.bracket or raise srm.max_trials)";
  throw StrengthReductionFailure(message.str());
}

// A trial that contradicts the bracket: the classifier's rest and failure
// rules are too loose so near the FOS.
std::string not_monotone(const SrmTrial& trial, const char* relation, double other) {
  return "trial F = " + std::to_string(trial.factor) + " " + relation + " F = " + std::to_string(other) +
         " (not monotone; the criterion is too loose near the FOS)";
}

// A trial's verdict into the bracket: a converged F raises its stable end,
// a failed F lowers its failing end and keeps its field (the smallest
// failed F gives the slip line).
void record_trial(SrmTrial trial, TrialField& field, Bracket& bracket, SrmResult& result) {
  if (trial.verdict == TrialClass::converged) {
    if (bracket.have_failed && trial.factor >= bracket.failing)
      result.warnings.push_back(not_monotone(trial, "converged above a failed", bracket.failing));
    else if (!bracket.have_converged || trial.factor > bracket.stable)
      bracket.stable = trial.factor;
    bracket.have_converged = true;
  } else {
    if (bracket.have_converged && trial.factor <= bracket.stable)
      result.warnings.push_back(not_monotone(trial, "failed below a converged", bracket.stable));
    if (!bracket.have_failed || trial.factor < bracket.failing) {
      bracket.failing = trial.factor;
      result.failure_field = std::move(field);
    }
    bracket.have_failed = true;
  }
  result.trials.push_back(std::move(trial));
}

// After a round: a consistent bracket (the largest converged F below the
// failed one), and the bracket ends still to be found moved past every
// factor tried.
void update_bracket_ends(Bracket& bracket, const std::vector<SrmTrial>& trials) {
  if (bracket.found() && bracket.stable >= bracket.failing) {
    double below = 0.0;
    for (const SrmTrial& trial : trials)
      if (trial.verdict == TrialClass::converged && trial.factor < bracket.failing)
        below = std::max(below, trial.factor);
    if (below > 0.0) bracket.stable = below;
    else bracket.have_converged = false;
  }
  auto tried = [&](double factor) {
    return std::any_of(trials.begin(), trials.end(),
                       [&](const SrmTrial& trial) { return std::abs(trial.factor - factor) < 1e-12; });
  };
  if (!bracket.have_converged)
    while (tried(bracket.next_low)) bracket.next_low /= 1.5;
  if (!bracket.have_failed)
    while (tried(bracket.next_high)) bracket.next_high *= 1.5;
}

const core::SrmSettings& required_srm(const core::Case& study_case) {
  if (!study_case.srm)
    throw core::missing_table(study_case.path, "srm", "", "an [srm] table");
  return *study_case.srm;
}

// The search's settings as applied, and the checks of the section: a
// flat ground is an error, fewer than 20 particles over the slope height a
// warning.
SrmResult describe_search(const core::Case& study_case, const SlopeFace& face) {
  const core::SrmSettings& srm = *study_case.srm;
  const core::SphSrmSettings& config = srm.sph;
  const core::SphSettings& sph_config = *study_case.sph;
  SrmResult result;
  result.water_time = config.water_time.value_or(study_case.lem ? study_case.lem->time : 0.0);
  result.damping = config.damping;
  result.ramp_time = config.ramp_time;
  result.parallel_trials = config.parallel_trials;
  result.criterion.settling_time = config.settling_time;
  result.criterion.window = config.window;
  result.criterion.rate_tolerance = config.rate_tolerance;
  result.criterion.failure_displacement = config.failure_displacement;
  result.criterion.confirmations = config.confirmations;
  result.criterion.max_time = config.max_time;
  result.criterion.height = face.height;
  if (!(face.height > 0.0))
    throw core::CaseError({study_case.path + ":" + std::to_string(srm.source_line) +
                           ":1: srm: the ground surface is flat (expected a slope: strength reduction "
                           "needs a height)"});
  // Near the FOS a coarse slope slides a few per cent of its height and
  // comes to rest again, which the rest criterion calls converged:
  // Griffiths & Lane ex. 1 with 10 and 13 particles over H gives +6.8 %
  // against Bishop, with 20 +3.6 % (docs/sph-srm.md, resolution).
  const double particles_over_height = face.height / sph_config.dx;
  if (particles_over_height < 20.0) {
    std::ostringstream note;
    note << "sph.dx = " << sph_config.dx << " m puts " << std::lround(particles_over_height)
         << " particles over the slope height " << face.height
         << " m; below 20 the SPH FOS can be several per cent too high (docs/sph-srm.md)";
    result.warnings.push_back(note.str());
  }
  return result;
}

// The search's checkpoint: the initial state's result and particles, the
// trials and the bracket (and what the result has gathered so far).
void put_search(CheckpointWriter& writer, const SrmResult& result, const TrialStart& start, const Bracket& bracket) {
  writer.put(result.loading);
  writer.put(result.loading_elapsed_s);
  writer.put<std::int64_t>(result.particle_steps);
  put_particles(writer, start.soil);
  put_particles(writer, start.boundary);
  writer.put(bracket);
  writer.put<std::uint64_t>(result.trials.size());
  for (const SrmTrial& trial : result.trials) put_trial(writer, trial);
  put_field(writer, result.failure_field);
  writer.put<std::uint64_t>(result.warnings.size());
  for (const std::string& warning : result.warnings) writer.put_string(warning);
}

void get_search(CheckpointReader& reader, SrmResult& result, TrialStart& start, Bracket& bracket,
                const SphSolver<2>& loading) {
  result.loading = reader.get<GravityLoadingResult>();
  result.loading_elapsed_s = reader.get<double>();
  result.particle_steps = static_cast<long>(reader.get<std::int64_t>());
  start.soil = get_particles(reader);
  start.boundary = get_particles(reader);
  if (start.soil.size() != loading.n_soil() || start.boundary.size() != loading.n_boundary())
    throw core::CheckpointError("its particle counts are not this case's (another dx?)");
  bracket = reader.get<Bracket>();
  result.trials.resize(reader.get_count(sizeof(double)));
  for (SrmTrial& trial : result.trials) trial = get_trial(reader);
  result.failure_field = get_field(reader);
  result.warnings.resize(reader.get_count(sizeof(std::uint64_t)));
  for (std::string& warning : result.warnings) warning = reader.get_string();
  AnalysisCheckpoint::expect_end(reader);
}

// The equilibrated particles the trials start from (the initial state,
// sph/analyses/initial_state.h), velocities zero.
void equilibrate(SphSolver<2>& loading, const core::Case& study_case, Clock::time_point loading_start,
                 SrmResult& result, TrialStart& start) {
  const core::SphSettings& sph_config = *study_case.sph;
  result.loading = establish_initial_state(loading, study_case.section, sph_config);
  result.loading_elapsed_s = seconds_since(loading_start);
  result.particle_steps += static_cast<long>(loading.n_soil()) * result.loading.steps;
  require_at_rest(result.loading, sph_config);
  const std::size_t n_soil = loading.n_soil();
  start.soil.resize(n_soil);
  for (std::size_t i = 0; i < n_soil; ++i) {
    start.soil.copy_from(loading.particles(), i, i);
    start.soil.velocity[i].setZero();
  }
  start.boundary.resize(loading.n_boundary());
  for (std::size_t b = 0; b < loading.n_boundary(); ++b) start.boundary.copy_from(loading.particles(), n_soil + b, b);
}

// Monitored points: the soil particles nearest to the crest, the toe and
// the quarter points of the face, half a spacing below the ground.
void choose_monitored_points(const core::Section& section, const SlopeFace& face, double dx, TrialStart& start,
                             SrmResult& result) {
  for (double share : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const double x = face.crest.x + share * (face.toe.x - face.crest.x);
    const Vector<2> target(x, section.surface_elevation(x) - 0.5 * dx);
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < start.soil.size(); ++i) {
      const double distance = (start.soil.position[i] - target).squaredNorm();
      if (distance < best) {
        best = distance;
        nearest = i;
      }
    }
    if (std::find(start.monitored_ids.begin(), start.monitored_ids.end(), start.soil.id[nearest]) ==
        start.monitored_ids.end()) {
      start.monitored_ids.push_back(start.soil.id[nearest]);
      result.monitored_points.push_back(core::Point{start.soil.position[nearest][0], start.soil.position[nearest][1]});
    }
  }
}

// Bracket, then bisect — or divide the bracket among the trials that run
// at once (`local` threads on each of the ranks) — until the bracket is
// narrower than srm.fos_tolerance; `after_round` checkpoints.
void search_factor_of_safety(const TrialStart& start, const core::SrmSettings& srm, int local, const RankLayout& ranks,
                             const SrmOptions& options, Bracket& bracket, SrmResult& result,
                             const std::function<void()>& after_round) {
  const int workers = local * ranks.size;
  while (!bracket.narrower_than(srm.fos_tolerance)) {
    const std::vector<double> factors = next_factors(bracket, srm.fos_tolerance, workers);
    check_trial_budget(bracket, result.trials.size() + factors.size(), srm);
    RoundShare round = run_round(start, factors, local, ranks);
    for (std::size_t k = 0; k < factors.size(); ++k) {
      result.particle_steps += static_cast<long>(start.soil.size()) * round.trials[k].steps;
      if (options.progress) options.progress(describe(round.trials[k]));
      record_trial(std::move(round.trials[k]), round.fields[k], bracket, result);
    }
    if (options.trials_changed) options.trials_changed(result.trials);
    update_bracket_ends(bracket, result.trials);
    after_round();
  }
}

// The slip line of the smallest failed F, on the initial positions.
void find_slip_band(const core::Case& study_case, SrmResult& result) {
  std::vector<core::Point> positions;
  std::vector<double> strains;
  const Particles<2>& soil = result.failure_field.soil;
  for (std::size_t i = 0; i < soil.size(); ++i) {
    positions.push_back(core::Point{soil.initial_position[i][0], soil.initial_position[i][1]});
    strains.push_back(soil.plastic_shear_strain[i]);
  }
  ShearBandOptions band_options;
  band_options.band_fraction = study_case.srm->sph.band_fraction;
  result.slip_band = extract_shear_band(study_case.section, positions, strains, study_case.sph->dx, band_options);
  if (result.slip_band.line.size() < 2)
    result.warnings.push_back("no shear band found in the failed trial's plastic strain");
}

// The solver of the initial state, with the loading's models; the
// section's models are made too, so that missing material data is
// reported before any work.
SphSolver<2> make_loading_solver(const core::Case& study_case, const SlopeModel& model) {
  auto loading_models = make_loading_models(study_case, 1.0);
  make_section_models(study_case, study_case.sph->model, 1.0);
  return SphSolver<2>(model.soil, model.boundary, model.settings, std::move(loading_models));
}

void describe_set_up(SrmResult& result, const SphSolver<2>& loading, const core::SphSettings& sph_config,
                     const SrmOptions& options) {
  result.n_particles = loading.n_soil();
  result.n_boundary_particles = loading.n_boundary();
  result.dx = sph_config.dx;
  result.smoothing_length = loading.settings().smoothing_length;
  result.time_step = loading.time_step();
  result.sound_speed = loading.settings().sound_speed;
  if (options.progress) {
    std::ostringstream line;
    line << "gravity loading: " << loading.n_soil() << " particles, dt = " << loading.time_step() << " s";
    options.progress(line.str());
  }
}

// This rank's part of options.checkpoint_file (none without one).
AnalysisCheckpoint search_checkpoint(const core::Case& study_case, const SrmOptions& options, const RankLayout& ranks) {
  return AnalysisCheckpoint(
      options.checkpoint_file.empty()
          ? std::filesystem::path()
          : core::checkpoint_part_path(options.checkpoint_file, static_cast<unsigned>(ranks.rank),
                                       static_cast<unsigned>(ranks.size)),
      {sph_srm_checkpoint_format, "", "", "[sph] / [srm]"}, study_case.input_json, options.stop_after_checkpoints);
}

// The initial state, the trials and the bracket from the checkpoint.
void resume_search(const AnalysisCheckpoint& checkpoint, const SphSolver<2>& loading, const SrmOptions& options,
                   SrmResult& result, TrialStart& start, Bracket& bracket) {
  CheckpointReader reader = checkpoint.open();
  checkpoint.read([&] { get_search(reader, result, start, bracket, loading); });
  result.resumed = true;
  result.resumed_trials = static_cast<int>(result.trials.size());
  if (options.progress)
    options.progress("resumed from " + checkpoint.file().filename().string() + ": the loading and " +
                     std::to_string(result.resumed_trials) + " trials");
  if (options.trials_changed && !result.trials.empty()) options.trials_changed(result.trials);
}

// What every trial shares besides the particles, and the particles made
// the same on every rank: under MPI every rank has loaded the same section
// the same way, but rank 0's state is sent to all the same, so that no rank
// restarts from one that differs in the last bits (a different thread
// count on another node).
void complete_trial_start(TrialStart& start, const core::Case& study_case, const SolverSettings<2>& settings,
                          const SrmResult& result, const RankLayout& ranks) {
  start.study_case = &study_case;
  start.settings = settings;
  start.criterion = result.criterion;
  start.damping = study_case.srm->sph.damping;
  start.ramp_time = study_case.srm->sph.ramp_time;
  broadcast_particles(start.soil, ranks);
  broadcast_particles(start.boundary, ranks);
}

}  // namespace

SrmResult run_strength_reduction(const core::Case& study_case,
                                 std::shared_ptr<const core::PorePressureField> water,
                                 const SrmOptions& options) {
  const auto start_time = Clock::now();
  const core::SrmSettings& srm = required_srm(study_case);
  SlopeModel model = build_slope_model(study_case);
  const core::SphSettings& sph_config = *study_case.sph;
  const SlopeFace face = find_slope_face(study_case.section);
  const RankLayout ranks = world_ranks();
  SrmResult result = describe_search(study_case, face);
  // The static question is asked of the water at srm.sph.water_time.
  if (water) model.settings.pore_pressure = core::TimeMappedPorePressure::frozen(water, result.water_time);

  // The solver of the initial state, once.
  const auto loading_start = Clock::now();
  SphSolver<2> loading = make_loading_solver(study_case, model);
  describe_set_up(result, loading, sph_config, options);

  // Checkpoints after the initial state and after every round; a resumed
  // search takes the equilibrated particles, the trials and the bracket
  // from this rank's part.
  AnalysisCheckpoint checkpoint = search_checkpoint(study_case, options, ranks);
  const bool resuming =
      options.resume && checkpoint.enabled() && on_every_rank(std::filesystem::exists(checkpoint.file()), ranks);
  TrialStart start;
  Bracket bracket;
  bracket.next_low = srm.bracket.first;
  bracket.next_high = srm.bracket.second;
  const auto write_checkpoint = [&] {
    checkpoint.write([&](CheckpointWriter& writer) { put_search(writer, result, start, bracket); },
                     [&] { return " (" + std::to_string(result.trials.size()) + " trials)"; });
    result.checkpoints_written = checkpoint.written();
  };
  if (resuming) resume_search(checkpoint, loading, options, result, start, bracket);
  else equilibrate(loading, study_case, loading_start, result, start);
  model.settings.nan_injection = options.nan_injection;  // the trials', not the loading's
  complete_trial_start(start, study_case, model.settings, result, ranks);
  choose_monitored_points(study_case.section, face, sph_config.dx, start, result);

  // The search: parallel_trials threads on each of the MPI ranks.
  const int local = std::clamp(srm.sph.parallel_trials, 1, 2);
  result.threads = local == 1 ? omp_get_max_threads() : local;
  result.mpi_ranks = ranks.size;
  if (!resuming) write_checkpoint();  // the initial state
  const auto trials_start = Clock::now();
  search_factor_of_safety(start, srm, local, ranks, options, bracket, result, write_checkpoint);
  result.trials_elapsed_s = seconds_since(trials_start);
  result.stable_factor = bracket.stable;
  result.failing_factor = bracket.failing;
  result.fos = 0.5 * (bracket.stable + bracket.failing);

  find_slip_band(study_case, result);
  result.elapsed_s = seconds_since(start_time);
  return result;
}

}  // namespace slopelab::sph
