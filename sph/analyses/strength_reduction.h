#pragma once
// SPH strength reduction with convergent and unconvergent trials, as Bui et
// al. (2009) use it on SPH slopes.
//
// 1. The initial state once (sph/analyses/initial_state.h): K0 stresses and/or the
//    particles loaded by gravity with local damping until at rest ([sph]
//    initial_stress, gravity_loading; held elastic unless
//    gravity_loading.elastic = false), under the water of
//    srm.sph.water_time; the equilibrated particles are kept in memory.
// 2. Trial F: a solver restarts from that copy with every material's
//    strength reduced, c / F and φ_F = atan(tan φ / F), ψ ≤ φ_F
//    (core::reduced_strength) — at once, or rising linearly from 1 to F over
//    srm.sph.ramp_time. The equilibrated stress is first returned onto the
//    yield surface of the starting factor (the Drucker–Prager tension
//    cracking and stress scaling of sph/models/drucker_prager.h with zero strain
//    rate), velocities are zero, displacements and plastic strain start from
//    zero. It runs with local
//    damping srm.sph.damping (quasi-static: damping changes how fast a
//    stable slope comes to rest, not where; a failing one still accelerates)
//    until the trial classifier (sph/analyses/trial_classifier.h) is certain.
// 3. F is bracketed — the lower end divided by 1.5 until it converges, the
//    upper multiplied by 1.5 until it fails — and bisected until the bracket
//    [largest converged, smallest failed] is narrower than srm.fos_tolerance;
//    FOS = its midpoint. srm.max_trials caps the trials in all. Trials that
//    run at once — srm.sph.parallel_trials threads (one each) on each MPI
//    rank under `mpirun -np N` (sph/analyses/trial_ranks.h) — divide the bracket
//    among them: W workers put W points into it per round (bisection for
//    one; two start with both ends of the bracket).
// 4. Checkpoints (SrmOptions::checkpoint_file, each MPI rank its part):
//    after the gravity loading and after every round, holding the
//    equilibrated particles, the trials and the bracket; a resumed search
//    restarts from them instead of loading again and runs the trials an
//    uninterrupted one would have run, with the same results (the trials
//    are deterministic for a fixed thread count).
// 5. The slip line is the ridge of the accumulated plastic shear strain of
//    the failed trial with the smallest F (the "unconvergent solution" of
//    Bui et al. 2009), on the particles' initial positions (sph/analyses/shear_band.h).
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/case.h"
#include "core/non_finite_state.h"
#include "core/pore_pressure_field.h"
#include "sph/analyses/gravity_loading.h"
#include "sph/numerics/particles.h"
#include "sph/analyses/shear_band.h"
#include "sph/analyses/trial_classifier.h"

namespace slopelab::sph {

struct DisplacementSample {
  double time = 0.0;                    // s since the trial's start
  double monitored_displacement = 0.0;  // m, largest over the monitored points (classified)
  double max_displacement = 0.0;        // m, largest over all soil particles
};

struct SrmTrial {
  double factor = 0.0;
  TrialClass verdict = TrialClass::undecided;
  std::string reason;
  double decision_time = 0.0;               // s simulated
  double final_max_displacement = 0.0;      // m, all soil particles
  double final_monitored_displacement = 0.0;
  long steps = 0;
  double elapsed_s = 0.0;                   // wall time
  std::vector<DisplacementSample> history;
};

// The state of the soil at the end of a trial (its soil particles, with the
// initial positions of the trial's start).
struct TrialField {
  double factor = 0.0;
  double time = 0.0;
  Particles<2> soil;
};

struct SrmResult {
  double fos = 0.0;             // midpoint of the final bracket
  double stable_factor = 0.0;   // largest converged F
  double failing_factor = 0.0;  // smallest failed F
  std::vector<SrmTrial> trials;  // in the order run
  TrialCriterion criterion;      // as applied (height = the slope height)
  double damping = 0.0;
  double ramp_time = 0.0;  // s, F rises from 1 to the trial's F over this
  double water_time = 0.0;
  int parallel_trials = 1;
  int mpi_ranks = 1;  // ranks that took trials (mpirun -np N)
  std::vector<core::Point> monitored_points;  // equilibrated positions
  GravityLoadingResult loading;
  double loading_elapsed_s = 0.0;
  TrialField failure_field;  // of the smallest failed F
  ShearBand slip_band;       // from failure_field (initial positions)
  std::size_t n_particles = 0, n_boundary_particles = 0;
  double dx = 0.0, smoothing_length = 0.0, time_step = 0.0, sound_speed = 0.0;
  int threads = 1;
  long particle_steps = 0;   // soil particles × steps over all trials
  double trials_elapsed_s = 0.0;
  double elapsed_s = 0.0;
  std::vector<std::string> warnings;
  int checkpoints_written = 0;  // by this run
  bool resumed = false;         // the loading (and resumed_trials) from a checkpoint
  int resumed_trials = 0;
};

struct SrmOptions {
  // One line per trial (and the loading) to report progress.
  std::function<void(const std::string&)> progress;
  // Called with every trial so far after each round of trials, so that the
  // caller can write them out and a killed search leaves the trials it had run.
  std::function<void(const std::vector<SrmTrial>&)> trials_changed;
  // Non-empty: a checkpoint after the loading and after every round
  // (under mpirun each rank writes its part, core::checkpoint_part_path).
  std::filesystem::path checkpoint_file;
  // Continue from checkpoint_file when every rank has its part (else start
  // afresh); a checkpoint of another case is an error (core::CheckpointError).
  bool resume = false;
  // > 0: throw core::CheckpointInterrupted after writing this many checkpoints (tests:
  // a killed search).
  int stop_after_checkpoints = 0;
  // Tests (--inject-nan): a NaN in each trial's state at this step of the
  // trial (core/non_finite_state.h): it ends the search, it is not a failed trial.
  core::NanInjection nan_injection;
};


// Raised when no bracket is found within srm.max_trials (exit status 1).
class StrengthReductionFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The case's [srm] with [srm.sph] and [sph] on its section with `water`
// (none: dry; a time-dependent field is frozen at srm.sph.water_time).
// Throws core::CaseError for missing tables or material data.
SrmResult run_strength_reduction(const core::Case& study_case,
                                 std::shared_ptr<const core::PorePressureField> water,
                                 const SrmOptions& options = {});

}  // namespace slopelab::sph
