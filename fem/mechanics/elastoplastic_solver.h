#pragma once
// Plane-strain elasto-plastic FE solver for the section: the
// mechanics behind strength reduction (fem/mechanics/strength_reduction.h) and the
// strip footing (fem/mechanics/strip_footing.h). The theory and the algorithm are
// written out at the top of fem/mechanics/elastoplastic_solver.cc, deal.II-tutorial
// style; this header hides deal.II behind a pointer to an implementation so
// that its users compile fast.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/non_finite_state.h"
#include "core/checkpoint.h"
#include "core/point.h"
#include "core/pore_pressure_field.h"
#include "core/section.h"
#include "core/srm_settings.h"
#include "core/units.h"
#include "fem/mechanics/constitutive_model.h"

namespace slopelab::fem {

// How far the loading has got: `gravity` scales every external load (body
// forces from the unit weights, pore pressures, surface pressures), 0 → 1;
// `settlement` is the prescribed displacement of a footing (m, downwards).
struct LoadState {
  double gravity = 0.0;
  double settlement = 0.0;
};

// One attempted load increment (converged or not), for the log.
struct IncrementLog {
  LoadState target;
  double strength_factor = 1.0;  // F of the increment
  bool converged = false;
  int iterations = 0;
  int elastic_iterations = 0;      // of `iterations`, those with the elastic matrix
  double relative_residual = 0.0;  // ‖R‖ / ‖F_ext‖ at the last iteration
  std::vector<double> residual_history;  // ‖R‖ / ‖F_ext‖ per iteration
  // max |u − u_committed| over the DoFs (m) at each iteration of
  // residual_history: the motion of the increment so far (with
  // ElastoplasticSetup::verdict_only, which alone reads it).
  std::vector<double> displacement_history;
  bool running_away = false;   // stopped by increment_running_away (fem/mechanics/increment_verdict.h)
};

struct LoadPathResult {
  bool converged = false;       // reached the target
  LoadState reached;            // last converged load
  int n_increments = 0;         // converged increments
  int n_cutbacks = 0;
  int n_iterations = 0;         // iterations in all (converged or not)
  int n_elastic_iterations = 0;  // of n_iterations, those with the elastic matrix
  std::vector<IncrementLog> increments;
  std::string failure;          // why and where it stopped, when not converged
  double strength_factor = 1.0;         // F of the committed state
  double failed_strength_factor = 0.0;  // F of the increment that found no equilibrium
};

// A rigid strip on the ground between x_min and x_max, pushed vertically
// by LoadState::settlement; rough: no horizontal slip either. The footing
// nodes are free while gravity (and the surcharge) are applied and held
// from the first settlement increment on.
struct FootingBoundary {
  double x_min = 0.0, x_max = 0.0;  // m
  bool rough = true;
  // Pa, on the whole ground, the strip included: the footing starts from
  // the same vertical stress as its surroundings (a strip left unloaded
  // beside a surcharge on cohesionless soil would heave), and its gross
  // pressure is surcharge + footing_force() / (x_max − x_min).
  double surcharge = 0.0;
};

// One pass of local refinement: every cell whose centre lies within
// `radius` of the segment a–b is split into four (hanging nodes are
// constrained, deal.II step-6).
struct RefinementZone {
  core::Point a, b;
  double radius = 0.0;  // m
};

// Committed state of one quadrature point (case coordinates).
struct QuadraturePointState {
  core::Point point;
  double weight = 0.0;  // m² per metre: quadrature weight × Jacobian (∫ f dΩ ≈ Σ f weight)
  std::size_t layer = 0;
  StressTensor stress;  // effective, Pa
  double equivalent_plastic_strain = 0.0;
  ReturnZone zone = ReturnZone::elastic;
};

struct ElastoplasticSetup {
  core::FemSolverSettings settings;
  const core::PorePressureField* water = nullptr;  // none: dry
  double water_unit_weight = core::water_unit_weight;  // N/m3, for ponding loads
  double time = 0.0;                               // s, pore pressures taken at
  double strength_factor = 1.0;                    // F: c / F, atan(tan φ / F)
  std::optional<FootingBoundary> footing;
  std::vector<core::Point> side_points;            // extra mesh vertices on the sides
  double body_force_scale = 1.0;                   // 0: weightless soil (footing factors N_c, N_q)
  std::vector<RefinementZone> refinements;         // applied in order after meshing
  // The strength reduction, which needs each trial's verdict, not the last
  // iterate of a collapse: an increment whose motion runs away fails
  // without using up max_iterations (fem/mechanics/increment_verdict.h).
  // (Giving up halvable gravity increments as hopeless, as strength ones
  // are, was measured and dropped: on ACADS 1(a) and the two-layer cut of
  // docs/performance.md it gained nothing.)
  bool verdict_only = false;
  // Tests (--inject-nan): the committed displacement gets a NaN after this
  // many converged increments (core/non_finite_state.h).
  core::NanInjection nan_injection;
};

class ElastoplasticSolver {
 public:
  // Meshes the section (fem/mesh/section_mesh.h), distributes the DoFs and builds
  // one constitutive model per layer from its material (E, ν, c, φ, ψ; a
  // missing group is core::MissingMaterialData).
  ElastoplasticSolver(const core::Section& section, const ElastoplasticSetup& setup);
  ~ElastoplasticSolver();
  ElastoplasticSolver(const ElastoplasticSolver&) = delete;
  ElastoplasticSolver& operator=(const ElastoplasticSolver&) = delete;

  // Back to zero displacement, stress and history, with strength factor F
  // (the mesh and the loads are kept).
  void reset(double strength_factor);

  // Refinement over the mechanism (adaptive_refinements in [footing.fem],
  // [srm.fem]): the `fraction` of the cells with the largest ∫ Δε̄^p dΩ
  // over the last committed increment — the collapse mechanism; the
  // accumulated ε̄^p when that increment was elastic — (only cells that
  // yielded) are split into four, the
  // DoFs distributed anew, and the solver reset to zero state at the
  // committed F — the analysis is then repeated from the start on the
  // refined mesh. Returns the number of cells split (0: nothing yielded).
  std::size_t refine_where_plastic(double fraction);

  // Loads from the committed state to `target` in `settings.load_steps`
  // equal increments, each solved by Newton's method with a line search
  // (fem/mechanics/elastoplastic_path.cc); an increment that does not converge within
  // max_iterations is halved, at most max_cutbacks times. Commits every
  // converged increment.
  LoadPathResult advance(const LoadState& target, int n_increments);

  // Strength reduction from the committed (equilibrium) state at the
  // current load: F goes from its committed value to `strength_factor` in
  // n_increments equal increments, cut back and committed as advance()
  // does — down to increments of `smallest_increment` in F when it is
  // positive, else max_cutbacks times. Each increment starts from the
  // committed strains; the stresses the weaker soil can no longer carry are
  // returned to its yield surface and Newton redistributes the
  // out-of-balance force (the incremental safety analysis of PLAXIS, "Msf").
  LoadPathResult reduce_strength(double strength_factor, int n_increments, double smallest_increment = 0.0);
  double strength_factor() const;  // F of the committed state

  std::size_t n_cells() const;  // in all (every rank)
  std::size_t n_dofs() const;   // in all (every rank)
  // MPI ranks the mesh is distributed over (1: the serial solver; the
  // distributed one may run on one rank too, FemSolverSettings::parallel).
  unsigned n_ranks() const;
  const LoadState& load() const;
  // Largest nodal displacement magnitude (m) of the committed state, or of
  // the last Newton iterate (after a failure).
  double max_displacement(bool last_iterate = false) const;
  // Displacement (m) at a point of the section (committed state).
  core::Point displacement_at(const core::Point& point) const;
  // Vertical force per metre (N/m, positive pushing down) the footing
  // exerts on the soil beyond the surcharge: the virtual work of the
  // residual in a unit settlement of the footing, hanging DoFs next to it
  // included ((5) in the .cc; committed state).
  double footing_force() const;
  // What the Newton steps cost in linear algebra so far (one sparse LU of
  // the tangent per step; solve_newton_step in the .cc).
  struct LinearSolverStatistics {
    long factorisations = 0;  // numeric LU factorisations
    std::string method;       // "UMFPACK" (serial) or the distributed direct solver
  };
  LinearSolverStatistics linear_solver_statistics() const;
  // Of the cells of this rank (every cell with the serial solver).
  std::vector<QuadraturePointState> quadrature_states(bool last_iterate = false) const;
  // Position and displacement of every node (on every rank): the committed displacement,
  // or (failed_increment) the last Newton iterate minus the committed one —
  // the motion of the increment that found no equilibrium.
  struct NodalDisplacement {
    core::Point point;
    core::Point displacement;
  };
  std::vector<NodalDisplacement> nodal_displacements(bool failed_increment = false) const;
  // The motion of the last converged increment: committed displacement
  // minus the one committed before it.
  std::vector<NodalDisplacement> last_increment_displacements() const;
  // displacement (vector), equivalent plastic strain and return zone per
  // cell, layer: VTU for ParaView, written atomically.
  void write_vtu(const std::filesystem::path& path, bool last_iterate = false) const;

  // Checkpoints (a long footing run, fem/mechanics/strip_footing.h): the committed
  // state — displacements, the stress, history and return zone of every
  // quadrature point this process holds, the load, the strength factor and
  // the footing's reference — written to / read from this process's part of
  // a checkpoint. read_state needs a solver built from the same section and
  // setup (the same mesh, DoFs and, under MPI, rank count and partition);
  // what does not match is core::CheckpointError. The resumed solver then
  // takes the same steps as the one that wrote the state.
  void write_state(core::CheckpointWriter& writer) const;
  void read_state(core::CheckpointReader& reader);

  // The discretisation behind the solver, serial or distributed
  // (fem/mechanics/elastoplastic_impl.h).
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace slopelab::fem
