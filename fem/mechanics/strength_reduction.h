#pragma once
// FE strength reduction (Griffiths & Lane 1999): every material's strength
// is divided by a trial factor F — c / F, φ_F = atan(tan φ / F), ψ limited to
// φ_F (the same definition as the LEM's FOS and the SPH's strength
// reduction). The first trial (the lower bracket end, ÷ 1.5 until stable)
// applies gravity from zero stress; every further trial starts from the
// equilibrium of the highest stable factor and reduces the strength at full
// gravity in increments of at most 0.1 in F (the incremental safety
// analysis of PLAXIS, "Msf"), halved when Newton does not converge within
// the iteration limit. A trial is stable when it reaches its F; it fails
// when an increment no larger than half the FOS tolerance finds no
// equilibrium, and that increment's F is the failing end. Converged
// sub-steps of a failing trial are stable trials. The upper end is moved
// ×1.5 while stable, then the bracket is bisected until it is narrower than
// the tolerance; the FOS is its midpoint. Each trial is logged (F, verdict,
// iterations, displacement), and the collapse is cross-checked by the jump
// of the crest displacement between the highest and the lowest stable trial.
// With srm.fem.adaptive_refinements = n the search is repeated n times, each
// on the mesh refined over the slip band of the previous highest stable
// factor (ElastoplasticSolver::refine_where_plastic), from the bracket
// [stable / 1.05, failing] of the previous pass; the result is the last
// pass's, every pass is in mesh_passes.
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/case.h"
#include "core/non_finite_state.h"
#include "core/pore_pressure_field.h"
#include "fem/mechanics/elastoplastic_solver.h"

namespace slopelab::fem {

struct SrmTrial {
  double factor = 0.0;
  bool stable = false;
  int increments = 0, cutbacks = 0, iterations = 0;
  double max_displacement = 0.0;    // m: committed (stable) or last Newton iterate (failed)
  double crest_displacement = 0.0;  // m, committed state at the crest (stable trials)
  double gravity_reached = 0.0;
  double elapsed_s = 0.0;
  std::string failure;
  std::vector<double> last_residuals;  // ‖R‖ / ‖F‖ per Newton iteration of the last increment
  // Every increment of the trial in order: its F, whether it converged
  // and its Newton iterations (the path the cut-backs took).
  struct Increment {
    double factor = 0.0;
    bool converged = false;
    int iterations = 0;
  };
  std::vector<Increment> path;
};

// One pass of the refinement over the mechanism ([srm.fem]
// adaptive_refinements): the mesh the search ran on and its result.
struct SrmMeshPass {
  std::size_t n_cells = 0, n_dofs = 0;
  std::size_t cells_split = 0;  // before this pass (0 for the first)
  double fos = 0.0, stable_factor = 0.0, failing_factor = 0.0;
  int newton_iterations = 0;
  double elapsed_s = 0.0;
};

struct SrmResult {
  double fos = 0.0;              // midpoint of the final bracket
  double stable_factor = 0.0;    // highest stable F
  double failing_factor = 0.0;   // lowest failing F
  std::vector<SrmTrial> trials;  // in the order run
  double displacement_jump = 0.0;  // crest displacement, highest stable / lowest stable trial
  core::Point crest;               // where the crest displacement is taken
  std::vector<core::Point> slip_line;  // lower boundary of the mass moving at failure (fem/mechanics/slip_line.h)
  std::string slip_line_source = "the failed increment";  // whose motion it bounds
  std::size_t n_cells = 0, n_dofs = 0;
  unsigned n_mpi_ranks = 1;  // ranks the mesh was distributed over (1: serial solver)
  int newton_iterations = 0;                                  // all trials
  ElastoplasticSolver::LinearSolverStatistics linear_solver;  // all trials
  double elapsed_s = 0.0;
  // Every pass, the first on the case's mesh; the fields above are the last
  // pass's (trials, FOS, slip line, mesh), the iteration count all passes'.
  std::vector<SrmMeshPass> mesh_passes;
  std::vector<std::string> warnings;
  int checkpoints_written = 0;  // by this process
  int resumed_trials = -1;      // trials restored from the checkpoint resumed (−1: none)
};

struct SrmOptions {
  std::optional<std::filesystem::path> vtu_folder;  // srm_stable.vtu, srm_failure.vtu
  bool progress = false;                            // one line per trial on stdout
  double time = 0.0;                                // s, pore pressures at
  // Called with every trial so far after each trial, so that the caller
  // can write them out and a killed search leaves the trials it had run.
  // With adaptive_refinements the trials start again with each pass.
  std::function<void(const std::vector<SrmTrial>&)> trials_changed;
  // The checkpoint, rewritten atomically after the lower end of the
  // bracket is found and after every further trial (empty: none); under
  // `mpirun -np N` each rank writes its part (core::checkpoint_part_path). Not
  // with adaptive_refinements.
  std::filesystem::path checkpoint_file;
  // Continue from checkpoint_file when it exists (else run from the start):
  // the same trials, FOS and slip line as the uninterrupted run.
  bool resume = false;
  // Tests: throw core::CheckpointInterrupted after writing this many checkpoints (0: never).
  int stop_after_checkpoints = 0;
  // Tests (--inject-nan): a NaN in the committed state after this many
  // converged increments (core/non_finite_state.h).
  core::NanInjection nan_injection;
};

// Raised when no bracket is found within max_trials (exit status 1).
class StrengthReductionFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The case's [srm] (with [srm.fem]) on its section with `water`.
SrmResult run_strength_reduction(const core::Case& study_case, const core::PorePressureField& water,
                                 const SrmOptions& options);

}  // namespace slopelab::fem
