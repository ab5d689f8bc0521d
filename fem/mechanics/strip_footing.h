#pragma once
// Bearing capacity of a rigid strip footing by the FE elasto-plastic solver:
// the footing of width B on the ground (founding depth D: the
// soil above is the surcharge γD beside it) is pushed down by prescribed
// vertical displacement of its nodes — rough: their horizontal displacement
// is held too, smooth: free — after gravity and the surcharge have been
// applied. Its gross bearing pressure at each settlement is the surcharge
// plus the vertical reaction of the footing nodes over the footing width
// (fem/mechanics/elastoplastic_solver.h, FootingBoundary). q_u is read from the
// load–settlement curve by a stated criterion (read_bearing_capacity).
//
// With footing.fem.adaptive_refinements = n the curve is computed n + 1
// times, each time on the mesh refined over the collapse mechanism of the
// previous one (ElastoplasticSolver::refine_where_plastic); the result is
// the last, every pass's q_u is in mesh_passes.
//
// Without footing.centre_x the section is the symmetric half: the footing's
// centre lies on the left side of the section, whose rollers (u_x = 0) are
// the symmetry condition of a vertical load on a symmetric section, and the
// model carries B/2 of the footing.
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/bearing_capacity.h"
#include "core/case.h"
#include "core/non_finite_state.h"
#include "core/pore_pressure_field.h"

namespace slopelab::fem {

struct FootingCurvePoint {
  double settlement = 0.0;  // m
  double pressure = 0.0;    // Pa, gross average pressure under the footing
  int iterations = 0;       // Newton iterations of this settlement step
  int cutbacks = 0;
};

using core::BearingCapacityReading;

// The FE curve read by core::read_bearing_capacity (core/bearing_capacity.h:
// peak-or-plateau / settlement-ratio, one copy for the FE and SPH footings).
BearingCapacityReading read_bearing_capacity(const std::vector<FootingCurvePoint>& curve, double width,
                                             const std::string& criterion, double settlement_ratio);

// One pass of the refinement over the mechanism ([footing.fem]
// adaptive_refinements): the mesh it ran on and what it gave.
struct FootingMeshPass {
  std::size_t n_cells = 0, n_dofs = 0;
  std::size_t cells_split = 0;  // before this pass (0 for the first)
  BearingCapacityReading bearing_capacity;
  bool reached_final_settlement = false;
  int newton_iterations = 0;
  double elapsed_s = 0.0;
};

struct FootingResult {
  std::vector<FootingCurvePoint> curve;  // from the state after gravity (s = 0)
  BearingCapacityReading bearing_capacity;
  bool half_model = true;
  double footing_x_min = 0.0, footing_x_max = 0.0;  // m, in the model
  double surcharge = 0.0;                           // Pa, footing.surcharge + γ D
  bool reached_final_settlement = false;
  std::string stop_reason;  // when it did not
  std::size_t n_cells = 0, n_dofs = 0;
  unsigned n_mpi_ranks = 1;  // ranks the mesh was distributed over (1: serial solver)
  std::string linear_solver;  // UMFPACK (serial) or the distributed direct solver
  int newton_iterations = 0;   // iterations in all (Newton or elastic-stiffness), gravity and settlement together
  int elastic_iterations = 0;  // of those, elastic-stiffness iterations ([footing.fem] iteration)
  int checkpoints_written = 0;   // by this process
  double resumed_from = -1.0;    // m, settlement of the checkpoint resumed (−1: none)
  long lu_factorisations = 0;  // numeric LU factorisations of the tangent (one per Newton step)
  double elapsed_s = 0.0;
  // Every pass, the first on the case's mesh; the fields above are the
  // last pass's (n_cells, n_dofs: its mesh; the iteration counts: all passes).
  std::vector<FootingMeshPass> mesh_passes;
  std::vector<std::string> warnings;
};

struct FootingOptions {
  std::optional<std::filesystem::path> vtu_path;  // the final state (footing_final.vtu)
  bool progress = false;                          // one line per settlement step
  // Called with the curve so far after every converged settlement step (and
  // after gravity: the point s = 0), so that the caller can write it out
  // and a killed run leaves the curve it had reached. With
  // adaptive_refinements the curve starts again with each pass.
  std::function<void(const std::vector<FootingCurvePoint>&)> curve_changed;
  // The checkpoint, rewritten atomically after every converged settlement
  // step (empty: none); under `mpirun -np N` each rank writes its part
  // beside it (core::checkpoint_part_path). Not with adaptive_refinements.
  std::filesystem::path checkpoint_file;
  // Continue from checkpoint_file when it exists (else run from the start):
  // the same curve and q_u as the uninterrupted run, bit for bit.
  bool resume = false;
  // Tests: throw core::CheckpointInterrupted after writing this many checkpoints
  // (0: never), as a run killed right after a checkpoint would stop.
  int stop_after_checkpoints = 0;
  // Tests (--inject-nan): a NaN in the committed state after this many
  // converged increments (core/non_finite_state.h).
  core::NanInjection nan_injection;
};

// The case's [footing] (with [footing.fem]) on its section with `water`.
// A footing edge off the ground's vertices or outside the section is a
// core::CaseError (exit status 2); no equilibrium under gravity is
// std::runtime_error.
FootingResult run_strip_footing(const core::Case& study_case, const core::PorePressureField& water,
                                const FootingOptions& options);

}  // namespace slopelab::fem
