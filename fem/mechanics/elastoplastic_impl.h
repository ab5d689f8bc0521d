#pragma once
// Inside ElastoplasticSolver (fem/mechanics/elastoplastic_solver.h): the load-path
// logic — increments, cut-backs, Newton with its line search,
// strength reduction — written once here (fem/mechanics/elastoplastic_path.cc) over a
// small interface to the discretisation, which has two implementations:
//  - serial (fem/mechanics/elastoplastic_solver.cc): deal.II Triangulation, deal.II
//    vectors, UMFPACK with the symbolic analysis reused (one process; the
//    G&L timing target is measured on it);
//  - distributed (fem/mechanics/elastoplastic_distributed.cc): p4est mesh
//    (parallel::distributed::Triangulation), Trilinos matrix and vectors,
//    a distributed direct solver (Amesos MUMPS), for `mpirun -np N`.
// Both assemble with the same per-cell kernel (fem/mechanics/elastoplastic_kernel.h).
// The interface works on the solver's named vectors (the iterate, the
// Newton step, the trial point of the line search, the committed state), so
// that the path logic never sees a vector type. Every value it reads (norms,
// admissibility) is the same on all ranks, so all ranks take the same
// decisions.
#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>

#include <functional>
#include <memory>
#include <vector>

#include "fem/mechanics/constitutive_model.h"
#include "fem/mechanics/elastoplastic_solver.h"

namespace slopelab::fem {

class QuadraturePointStore;

struct ElastoplasticSolver::Impl {
  Impl(const core::Section& section_, const ElastoplasticSetup& setup_) : section(section_), setup(setup_) {}
  virtual ~Impl() = default;

  const core::Section& section;
  ElastoplasticSetup setup;
  std::vector<std::unique_ptr<ConstitutiveModel>> layer_models;
  double model_factor = 1.0;      // F of layer_models
  double committed_factor = 1.0;  // F of the committed state
  LoadState committed_load;
  bool footing_active = false;    // the footing DoFs are prescribed
  bool trial_admissible = true;   // every stress update of the last assembly converged (all ranks)
  double footing_force = 0.0;     // (5), committed state
  long n_factorisations = 0;
  long committed_increments = 0;  // converged increments since the solver was built
  // The factorised elastic matrix K_e belongs to the active constraints
  // (gravity or footing) and the layer models; false when either changed.
  bool elastic_matrix_current = false;
  // Depth m of the Anderson acceleration of the elastic-stiffness
  // iterations (fem/seepage/anderson_mixing.h).
  static constexpr unsigned anderson_depth = 8;
  // Strength increments that may still be halved are abandoned after this
  // many iterations without reaching 100 × tolerance (solve_increment).
  static constexpr int strength_give_up_after = 8;
  // A halved increment that converged within this many iterations lets the
  // next one be twice as long again (follow_path).
  static constexpr int easy_increment_iterations = 6;

  // --- the load path (fem/mechanics/elastoplastic_path.cc) ---------------------------
  void build_models(double strength_factor);
  IncrementLog solve_increment(const LoadState& target, int give_up_after = 0);
  enum class NewtonOutcome { decreased, not_decreased, singular };
  NewtonOutcome newton_iteration(double& norm, double gravity);
  NewtonOutcome potential_line_search(double& norm, double gravity, double slope_at_start);
  bool elastic_iteration(double& norm, double gravity, bool plain);
  struct PathPoint {
    LoadState load;
    double strength_factor = 1.0;
  };
  LoadPathResult follow_path(int n_increments, const std::function<PathPoint(double)>& point_at,
                             double smallest = 0.0, int give_up_after = 0);
  LoadPathResult advance(const LoadState& target, int n_increments);
  LoadPathResult reduce_strength(double target_factor, int n_increments, double smallest_increment);
  void reset(double strength_factor);
  std::size_t refine_where_plastic(double fraction);
  // core::NonFiniteState when the committed state holds a NaN or an
  // infinity: before each increment starts from it.
  void check_committed_state(const LoadState& target) const;

  // --- the discretisation --------------------------------------------------
  // Mesh, DoFs, constraints, matrix, F_ext (after build_models).
  virtual void setup_system() = 0;
  // iterate ← committed.
  virtual void restart_from_committed() = 0;
  // The first Newton step of a settlement increment (apply_footing_predictor
  // in the serial solver); false if the tangent is singular.
  virtual bool footing_predictor(const LoadState& target) = 0;
  // The footing DoFs of the iterate at `settlement` below where they began.
  virtual void set_footing_displacement(double settlement) = 0;
  // R at the iterate (and the tangent): ‖R‖ over the free DoFs; sets
  // trial_admissible and the trial quadrature states.
  virtual double assemble_iterate(double gravity, bool with_matrix) = 0;
  // The same at the trial point iterate + α step.
  virtual double assemble_trial(double alpha, double gravity, bool with_matrix) = 0;
  virtual void accept_trial() = 0;  // iterate ← trial point
  // δ · (−R) at the point last assembled (δ the Newton step): the slope of
  // the incremental potential along the step, up to the sign.
  virtual double step_dot_rhs() const = 0;
  // step = K⁻¹ (−R), its constrained entries set by the active constraints;
  // false when K is singular (a mechanism has formed).
  virtual bool solve_newton_step() = 0;
  // The elastic-stiffness step at the iterate (the −R of its last
  // assembly): step = K_e⁻¹ (−R), K_e = ∫ B̄ᵀ D_e B̄ assembled and
  // factorised when !elastic_matrix_current; then Anderson-accelerated
  // unless `plain` (fem/seepage/anderson_mixing.h; `plain` also clears its
  // history). False if K_e is singular.
  virtual bool solve_elastic_step(bool plain) = 0;
  // Scale of the convergence test ‖R‖ ≤ tol · scale (of the last assembly).
  virtual double force_scale(double gravity) const = 0;
  // committed ← iterate, trial quadrature states; footing_force.
  virtual void commit_iterate() = 0;
  // Empty when every entry of the committed displacement is finite, else
  // which DoF is not (collective: the same answer's emptiness on all ranks).
  virtual std::string non_finite_committed_value() const = 0;
  // Tests: one entry of the committed displacement becomes NaN (collective).
  virtual void poison_committed_state() = 0;
  // The footing begins to push: its reference displacement is the committed one.
  virtual void start_footing() = 0;
  // Zero displacement, stress and history.
  virtual void clear_state() = 0;
  // The committed vectors and quadrature states of this process (the
  // checkpoint's discretisation part; ElastoplasticSolver::write_state
  // writes the load and factors around it). read_committed_state also sets
  // the iterate and the trial states to the committed ones.
  virtual void write_committed_state(core::CheckpointWriter& writer) const = 0;
  virtual void read_committed_state(core::CheckpointReader& reader) = 0;
  // --- refinement over the mechanism (refine_where_plastic, written once
  // in fem/mechanics/elastoplastic_path.cc over these) ----------------------------------
  virtual dealii::Triangulation<2>& mesh() = 0;
  // The states of the locally owned cells (plastic_strain_integrals).
  virtual const QuadraturePointStore& quadrature_points() const = 0;
  // The ranks that share the mesh (MPI_COMM_SELF for the serial solver).
  virtual MPI_Comm mpi_communicator() const = 0;
  // Splits the flagged cells, then distributes the DoFs and sets up
  // constraints, matrices and F_ext on the refined mesh as setup_system
  // does; the factorisations of the old matrices are forgotten first.
  virtual void refine_flagged_cells() = 0;

  // --- results ---------------------------------------------------------------
  virtual std::size_t n_cells() const = 0;
  virtual std::size_t n_dofs() const = 0;
  virtual unsigned n_ranks() const = 0;
  virtual std::string linear_solver_name() const = 0;
  virtual double max_displacement(bool last_iterate) const = 0;
  // max |iterate − committed| over the DoFs: how far the increment has
  // moved the body so far (all ranks).
  virtual double increment_displacement() const = 0;
  virtual core::Point displacement_at(const core::Point& point) const = 0;
  virtual std::vector<QuadraturePointState> quadrature_states(bool last_iterate) const = 0;
  virtual std::vector<NodalDisplacement> nodal_displacements(bool failed_increment) const = 0;
  virtual std::vector<NodalDisplacement> last_increment_displacements() const = 0;
  virtual void write_vtu(const std::filesystem::path& path, bool last_iterate) const = 0;
};

// The distributed discretisation on `communicator` (fem/mechanics/elastoplastic_distributed.cc).
std::unique_ptr<ElastoplasticSolver::Impl> make_distributed_elastoplastic(const core::Section& section,
                                                                          const ElastoplasticSetup& setup,
                                                                          MPI_Comm communicator);

}  // namespace slopelab::fem
