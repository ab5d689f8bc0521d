// Plane-strain elasto-plastic analysis of the section.
//
// What it solves. Quasi-static equilibrium of the soil skeleton in effective
// stress (Terzaghi), tension positive, pore pressure u positive in
// compression:
//   ∇·(σ' − u 1) + b = 0 in Ω,  b = (0, −γ)  (γ: total unit weight),   (1)
//   σ' = D : (ε(v) − ε^p),  ε^p from the return mapping of the chosen
//   model (fem/mechanics/mohr_coulomb.h, fem/mechanics/drucker_prager_plane_strain.h),   (2)
// with the base fixed (u = 0), rollers on both sides (u_x = 0), the ground
// free or loaded by ponded water p_w = γ_w h (traction −p_w n), surcharges,
// and optionally a rigid footing (prescribed displacement). In weak form,
// for every test function v,
//   R(u; v) = ∫ ε(v) : σ'(u) dΩ − λ [∫ v·b dΩ + ∫ u_w ∇·v dΩ + ∫ v·t dΓ] = 0,  (3)
// the pore-pressure term being the −∇·(u 1) load of (1) integrated by
// parts; λ ∈ [0, 1] is the gravity load factor. Suction (u < 0) is ignored,
// as in the LEM (lem/slice_geometry.cc): it would add unmeasured strength.
//
// Plane strain: ε_zz = ε_xz = ε_yz = 0. The models work on full 3D tensors,
// so σ_zz (and with it the intermediate principal stress of Mohr–Coulomb)
// comes out of the return mapping; only the in-plane components enter (3).
//
// Discretisation. FE_Q(p)² on the section mesh (fem/mesh/section_mesh.h:
// triangles split into quadrilaterals, material id = layer), p = 2 by
// default — quadratic elements do not lock under the isochoric plastic flow
// of ψ = 0 (Sloan & Randolph 1982 for the linear-element counter-example);
// Gauss quadrature with p + 1 points per direction; one committed history
// (ε^p, ε̄^p) per quadrature point (step-42 keeps its history likewise).
//
// Algorithm (de Souza Neto et al. 2008 §4.2, Box 4.2). The load path is cut
// into increments; in each, Newton's method on (3) with the consistent
// tangent K = ∫ Bᵀ D_alg B dΩ, which the return mappings provide, so that
// the iterations converge quadratically near the solution. A line search
// on the incremental potential (Crisfield 1991 §9.3; backtracking on ‖R‖
// for a step that does not descend it, fem/mechanics/elastoplastic_path.cc) keeps
// the iterations from overshooting where whole zones yield at once. An
// increment that does not converge within max_iterations is halved (at most
// max_cutbacks times); failing at the smallest increment is the
// non-convergence that strength reduction reads as collapse (Griffiths &
// Lane 1999). The linear systems (non-symmetric when ψ ≠ φ) are solved by
// UMFPACK, whose symbolic analysis of the fixed sparsity pattern is done
// once (ReusableUmfpack); the line search assembles the tangent only with
// the full step (and again at another step that is taken).
//
// Code layout: the load path (increments, cut-backs, Newton and its line
// search) is in fem/mechanics/elastoplastic_path.cc, the per-cell kernel (stress
// update, local residual and tangent, B-bar) in fem/mechanics/elastoplastic_kernel.cc;
// this file holds the serial discretisation (one process: deal.II vectors,
// UMFPACK) and fem/mechanics/elastoplastic_distributed.cc the distributed one (p4est,
// Trilinos, MUMPS) that `mpirun -np N` runs with more than one rank — the
// same equations assembled by the same kernel, the same path.
//
// Quadrature: Gauss (p+1)² by default, or p² (`integration = "reduced"`,
// Griffiths & Lane's 8-node elements with 2 × 2 points), which does not lock
// under isochoric plastic flow (φ = 0 Tresca footing), or (p+1)² with the
// volumetric strain projected, B-bar (`integration = "bbar"`, equation (4)
// in fem/mechanics/elastoplastic_kernel.h).
//
// Footing: a settlement increment starts with a predictor step whose
// footing DoFs carry the increment as inhomogeneous constraints
// (apply_footing_predictor); optional local refinement (RefinementZone)
// with hanging-node constraints, the external force condensed onto the
// parents of hanging nodes. The footing force is the virtual work of the
// residual in a unit virtual settlement v of the footing (v = 1 at its
// vertical DoFs, interpolated by the hanging-node constraints, 0 at the
// other DoFs):
//   F = −Σ_i v_i R_i,   R = F_int − λ F_ext over every DoF.                (5)
// At equilibrium R vanishes for every admissible v with v = 0 on the
// footing, so (5) does not depend on how v is continued into the soil; a
// plain sum of R over the footing DoFs is (5) only without hanging nodes
// next to the footing: where a refinement boundary meets the footing it
// dropped the force that the fine cells pass through the hanging DoFs to
// their footing parents (+6.6 % on the rough N_q footing, 2 m mesh).

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <umfpack.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>

#include "core/output.h"
#include "fem/seepage/anderson_mixing.h"
#include "fem/mechanics/elastoplastic_impl.h"
#include "fem/mechanics/elastoplastic_kernel.h"
#include "fem/mechanics/footing_constraints.h"
#include "fem/mesh/section_mesh.h"

namespace slopelab::fem {

using dealii::Point;

namespace {


// UMFPACK with the symbolic analysis (column ordering, elimination tree)
// done once for the sparsity pattern, which never changes between Newton
// iterations, and only the numeric factorisation repeated; deal.II's
// SparseDirectUMFPACK redoes both each time. Like deal.II, the CSR arrays
// of A are handed over as the CSC arrays of Aᵀ and solved with UMFPACK_At;
// UMFPACK wants the indices of each column sorted.
class ReusableUmfpack {
 public:
  ReusableUmfpack() {
    umfpack_dl_defaults(control_);
    // No iterative refinement: each of its steps is another residual and
    // solve, and Newton corrects the step anyway (−12 % run time on Griffiths
    // & Lane; METIS ordering was measured slower than the default AMD here).
    control_[UMFPACK_IRSTEP] = 0;
    // Not the symmetric strategy (UMFPACK_STRATEGY_SYMMETRIC): it made
    // Griffiths & Lane example 1 faster (16.8 → 13.8 s), but with it the FE
    // footing on the medium sand of the footing verification cases, whose
    // elastic-stiffness iterations converge slowly near the limit, no longer
    // converged past 0.06 m of settlement (q_u 372.5 instead of 488.5 kPa).
  }
  ~ReusableUmfpack() {
    if (numeric_) umfpack_dl_free_numeric(&numeric_);
    if (symbolic_) umfpack_dl_free_symbolic(&symbolic_);
  }
  ReusableUmfpack(const ReusableUmfpack&) = delete;
  ReusableUmfpack& operator=(const ReusableUmfpack&) = delete;

  // False when the matrix is singular (a mechanism has formed).
  bool factorize(const dealii::SparseMatrix<double>& matrix) {
    if (!symbolic_) analyse(matrix);
    std::size_t k = 0;
    for (std::size_t row = 0; row < matrix.m(); ++row)
      for (auto entry = matrix.begin(row); entry != matrix.end(row); ++entry) raw_[k++] = entry->value();
    for (std::size_t i = 0; i < values_.size(); ++i) values_[i] = raw_[order_[i]];
    if (numeric_) umfpack_dl_free_numeric(&numeric_);
    const auto status = umfpack_dl_numeric(starts_.data(), indices_.data(), values_.data(), symbolic_, &numeric_,
                                           control_, nullptr);
    return status == UMFPACK_OK;
  }

  // x = A⁻¹ rhs with the last factorisation.
  void solve(const dealii::Vector<double>& rhs, dealii::Vector<double>& x) const {
    const auto status = umfpack_dl_solve(UMFPACK_At, starts_.data(), indices_.data(), values_.data(), x.data(),
                                         rhs.data(), numeric_, const_cast<double*>(control_), nullptr);
    if (status != UMFPACK_OK) throw std::runtime_error("UMFPACK solve failed (status " + std::to_string(status) + ")");
  }

  // Drops the factorisation and the symbolic analysis (the pattern changes).
  void forget() {
    if (numeric_) umfpack_dl_free_numeric(&numeric_);
    if (symbolic_) umfpack_dl_free_symbolic(&symbolic_);
    numeric_ = symbolic_ = nullptr;
  }

 private:
  void analyse(const dealii::SparseMatrix<double>& matrix) {
    const std::size_t n = matrix.m();
    starts_.assign(n + 1, 0);
    indices_.clear();
    order_.clear();
    std::vector<std::pair<SuiteSparse_long, std::size_t>> row_entries;
    std::size_t k = 0;
    for (std::size_t row = 0; row < n; ++row) {
      row_entries.clear();
      for (auto entry = matrix.begin(row); entry != matrix.end(row); ++entry)
        row_entries.emplace_back(static_cast<SuiteSparse_long>(entry->column()), k++);
      std::sort(row_entries.begin(), row_entries.end());
      for (const auto& [column, position] : row_entries) indices_.push_back(column), order_.push_back(position);
      starts_[row + 1] = static_cast<SuiteSparse_long>(indices_.size());
    }
    raw_.resize(k);
    values_.resize(k);
    const auto size = static_cast<SuiteSparse_long>(n);
    const auto status =
        umfpack_dl_symbolic(size, size, starts_.data(), indices_.data(), nullptr, &symbolic_, control_, nullptr);
    if (status != UMFPACK_OK) throw std::runtime_error("UMFPACK symbolic analysis failed (status " + std::to_string(status) + ")");
  }

  double control_[UMFPACK_CONTROL];
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  std::vector<SuiteSparse_long> starts_, indices_;
  std::vector<std::size_t> order_;
  std::vector<double> raw_, values_;
};


// The serial discretisation: the whole mesh and every DoF in this process.
class SerialElastoplastic final : public ElastoplasticSolver::Impl {
 public:
  SerialElastoplastic(const core::Section& section_, const ElastoplasticSetup& setup_)
      : Impl(section_, setup_),
        fe(dealii::FE_Q<2>(setup_.settings.degree), 2),
        quadrature(setup_.settings.integration == "reduced" ? setup_.settings.degree : setup_.settings.degree + 1),
        face_quadrature(setup_.settings.degree + 1),
        kernel(fe, quadrature.size(), setup_.settings.degree, setup_.settings.integration == "bbar") {}

  // Neighbours within one level across vertices too, as p4est keeps them
  // (the distributed solver): the same refined meshes from the same marks.
  dealii::Triangulation<2> triangulation{dealii::Triangulation<2>::limit_level_difference_at_vertices};
  dealii::FESystem<2> fe;
  dealii::DoFHandler<2> dof_handler;
  dealii::QGauss<2> quadrature;
  dealii::QGauss<1> face_quadrature;
  unsigned n_q = 0;
  CellKernel kernel;

  dealii::AffineConstraints<double> constraints;          // base, sides (homogeneous)
  dealii::AffineConstraints<double> footing_constraints;  // the same plus the footing DoFs
  dealii::AffineConstraints<double> predictor_constraints;  // footing_constraints with the settlement increment
  bool using_predictor = false;
  std::vector<dealii::types::global_dof_index> footing_x_dofs, footing_y_dofs;
  dealii::Vector<double> footing_reference;  // displacement when the footing began to push
  // Unit virtual settlement of the footing: 1 at its vertical DoFs, the
  // hanging-node interpolation of that at hanging DoFs, 0 elsewhere
  // (footing_force, (5)).
  dealii::Vector<double> footing_virtual_settlement;

  dealii::SparsityPattern sparsity;
  dealii::SparseMatrix<double> matrix;
  ReusableUmfpack direct_solver;  // symbolic analysis of `sparsity` kept
  // Frozen-LU GMRES (the last LU preconditioning the next tangent) was
  // measured and removed: Griffiths & Lane example 1 at 36 570 DOFs had 2
  // GMRES solves in 284 Newton steps and took 389 s CPU against 375 s with
  // the direct solve alone; plastic zones change the tangent every iteration.
  // The elastic-stiffness iterations (fem/mechanics/elastoplastic_path.cc): K_e on
  // the same pattern, factorised once per constraint set and models.
  dealii::SparseMatrix<double> elastic_matrix;
  ReusableUmfpack elastic_solver;
  AndersonMixing<dealii::Vector<double>> anderson{anderson_depth};
  dealii::Vector<double> external_force;  // F_ext at λ = 1, every entry (reactions)
  dealii::Vector<double> external_force_condensed;  // the same with hanging-node loads moved to their parents
  dealii::Vector<double> rhs;             // −R, constrained entries zero
  dealii::Vector<double> raw_residual;    // R, every entry (reactions)
  dealii::Vector<double> solution, committed_solution, step, trial;
  dealii::Vector<double> previous_committed_solution;  // before the last commit (last_increment_displacements)

  // Per quadrature point, active_cell_index × n_q + q.
  QuadraturePointStore points;

  // --- set-up --------------------------------------------------------------

  void setup_system() override {
    build_section_mesh(section, setup.settings.mesh_size, triangulation, setup.side_points);
    refine_zones(triangulation, setup.refinements);
    setup_dofs();
  }

  dealii::Triangulation<2>& mesh() override { return triangulation; }
  const QuadraturePointStore& quadrature_points() const override { return points; }
  MPI_Comm mpi_communicator() const override { return MPI_COMM_SELF; }

  void refine_flagged_cells() override {
    // The matrices let go of the old pattern and the factorisations of the
    // old matrices before the DoFs change.
    direct_solver.forget();
    elastic_solver.forget();
    matrix.clear();
    elastic_matrix.clear();
    anderson.clear();
    triangulation.execute_coarsening_and_refinement();
    setup_dofs();
  }

  // DoFs, constraints, sparsity, vectors and F_ext on the current mesh.
  void setup_dofs() {
    using_predictor = false;
    footing_x_dofs.clear();
    footing_y_dofs.clear();
    dof_handler.reinit(triangulation);
    dof_handler.distribute_dofs(fe);
    n_q = quadrature.size();

    // Fixed base, rollers (u_x = 0) on both sides.
    for (dealii::AffineConstraints<double>* target : {&constraints, &footing_constraints}) {
      target->clear();
      add_section_constraints(dof_handler, setup.settings.element, *target);
    }
    if (setup.footing) {
      FootingDofs footing_dofs = constrain_footing_dofs(dof_handler, section, *setup.footing, setup.settings.mesh_size,
                                                        mpi_communicator(), footing_constraints);
      footing_x_dofs = std::move(footing_dofs.horizontal);
      footing_y_dofs = std::move(footing_dofs.vertical);
    }
    constraints.close();
    footing_constraints.close();
    footing_virtual_settlement.reinit(dof_handler.n_dofs());
    for (const auto dof : footing_y_dofs) footing_virtual_settlement(dof) = 1.0;
    constraints.distribute(footing_virtual_settlement);  // hanging DoFs from their parents

    dealii::DynamicSparsityPattern pattern(dof_handler.n_dofs(), dof_handler.n_dofs());
    // With hanging nodes the condensed matrix couples a node's parents.
    dealii::DoFTools::make_sparsity_pattern(dof_handler, pattern, constraints, true);
    sparsity.copy_from(pattern);
    matrix.reinit(sparsity);
    elastic_matrix.reinit(sparsity);
    for (dealii::Vector<double>* vector : {&external_force, &external_force_condensed, &rhs, &raw_residual, &solution,
                                           &committed_solution, &previous_committed_solution, &footing_reference, &step,
                                           &trial})
      vector->reinit(dof_handler.n_dofs());

    points.resize(triangulation.n_active_cells(), n_q);
    assemble_external_force();
  }

  // F_ext of (3) at λ = 1: gravity, pore pressures, ponding and surcharge.
  void assemble_external_force() {
    dealii::FEValues<2> fe_values(fe, quadrature, external_force_flags());
    dealii::FEFaceValues<2> face_values(fe, face_quadrature, external_force_face_flags());
    const unsigned n_local = fe.n_dofs_per_cell();
    dealii::Vector<double> local(n_local);
    std::vector<dealii::types::global_dof_index> dofs(n_local);
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      points.layer(cell->active_cell_index()) = cell->material_id();
      cell_external_force(section, setup, fe_values, face_values, cell, local,
                          points.cell_points(cell->active_cell_index()));
      cell->get_dof_indices(dofs);
      for (unsigned i = 0; i < n_local; ++i) external_force(dofs[i]) += local(i);
    }
    external_force_condensed = external_force;
    constraints.condense(external_force_condensed);
  }

  // --- assembly --------------------------------------------------------------

  // R(u) of (3) at load factor λ (and, with_matrix, the consistent tangent);
  // the trial stresses and histories of every quadrature point. Returns ‖R‖
  // over the free DoFs.
  double assemble(const dealii::Vector<double>& u, double gravity, bool with_matrix) {
    const dealii::AffineConstraints<double>& active =
        using_predictor ? predictor_constraints : footing_active ? footing_constraints : constraints;
    const dealii::FEValuesExtractors::Vector displacement(0);
    dealii::FEValues<2> fe_values(fe, quadrature, kernel.update_flags());
    const unsigned n_local = fe.n_dofs_per_cell();
    std::vector<dealii::types::global_dof_index> dofs(n_local);
    std::vector<dealii::SymmetricTensor<2, 2>> strains(n_q);
    if (with_matrix) matrix = 0.0;
    rhs = 0.0;
    raw_residual = 0.0;
    trial_admissible = true;
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      fe_values.reinit(cell);
      fe_values[displacement].get_function_symmetric_gradients(u, strains);
      cell->get_dof_indices(dofs);
      const std::size_t k = cell->active_cell_index();
      const ConstitutiveModel& model = *layer_models[points.layer(k)];
      if (!kernel.assemble(fe_values, cell->center(), cell->diameter(), strains, model, points.cell_states(k),
                           with_matrix))
        trial_admissible = false;
      // F_ext is added globally below.
      for (unsigned i = 0; i < n_local; ++i) raw_residual(dofs[i]) -= kernel.local_rhs(i);
      if (with_matrix)
        active.distribute_local_to_global(kernel.local_matrix, kernel.local_rhs, dofs, matrix, rhs);
      else
        active.distribute_local_to_global(kernel.local_rhs, dofs, rhs);
    }
    // −R = λ F_ext − F_int on the free DoFs; R everywhere for the reactions.
    for (dealii::types::global_dof_index i = 0; i < rhs.size(); ++i) {
      raw_residual(i) -= gravity * external_force(i);
      if (!active.is_constrained(i)) rhs(i) += gravity * external_force_condensed(i);
    }
    return rhs.l2_norm();
  }

  double assemble_iterate(double gravity, bool with_matrix) override {
    return assemble(solution, gravity, with_matrix);
  }

  double assemble_trial(double alpha, double gravity, bool with_matrix) override {
    trial = solution;
    trial.add(alpha, step);
    return assemble(trial, gravity, with_matrix);
  }

  void accept_trial() override { solution = trial; }
  double step_dot_rhs() const override { return step * rhs; }

  void restart_from_committed() override { solution = committed_solution; }

  // Scale for the convergence test ‖R‖ ≤ tol · scale: the external force and
  // the internal forces (which carry the reactions of a footing).
  double force_scale(double gravity) const override {
    double internal = 0.0;
    for (dealii::types::global_dof_index i = 0; i < raw_residual.size(); ++i) {
      const double f_int = raw_residual(i) + gravity * external_force(i);
      internal += f_int * f_int;
    }
    return std::max({gravity * external_force.l2_norm(), std::sqrt(internal), 1e-30});
  }

  void set_footing_displacement(double settlement) override {
    for (const auto dof : footing_y_dofs) solution(dof) = footing_reference(dof) - settlement;
    for (const auto dof : footing_x_dofs) solution(dof) = footing_reference(dof);
    // The DoFs constrained in terms of footing DoFs follow them: hanging
    // nodes next to the footing and the 8-node cells' centres
    // (footing_constraints, closed with the footing DoFs fixed, no longer
    // refer to them).
    constraints.distribute(solution);
  }

  // --- one increment ---------------------------------------------------------

  // The first Newton step of a settlement increment (deal.II step-42 does
  // the same): from the committed state, K δ = −R with the increment Δs of
  // the footing DoFs as inhomogeneous constraints, so that −K_fc Δs moves
  // to the right-hand side and the settlement spreads into the soil through
  // the committed tangent. Setting the footing DoFs alone would strain one
  // row of elements by Δs / h, yield it all at once and cost Newton tens of
  // iterations and cut-backs per increment. False if the tangent is singular.
  bool footing_predictor(const LoadState& target) override {
    // With the increment, and the DoFs tied to footing DoFs following it
    // (fem/mechanics/footing_constraints.h).
    const double increment = target.settlement - committed_load.settlement;
    predictor_constraints.clear();
    close_footing_increment(constraints, footing_y_dofs, footing_x_dofs, increment, predictor_constraints);
    using_predictor = true;
    assemble(solution, target.gravity, true);
    using_predictor = false;
    if (!factorize_and_solve()) return false;
    predictor_constraints.distribute(step);
    solution += step;
    return true;
  }

  // The Newton step K δ = rhs (= −R) by the sparse LU of the current
  // tangent (symbolic analysis reused). False when K is singular (a
  // mechanism has formed).
  bool factorize_and_solve() {
    step = 0.0;
    ++n_factorisations;
    if (!direct_solver.factorize(matrix)) return false;
    direct_solver.solve(rhs, step);
    return true;
  }

  bool solve_newton_step() override {
    if (!factorize_and_solve()) return false;
    (footing_active ? footing_constraints : constraints).distribute(step);  // homogeneous: constrained entries stay 0
    return true;
  }

  bool solve_elastic_step(bool plain) override {
    if (!elastic_matrix_current) {
      // The active constraints (not the predictor's).
      assemble_elastic_matrix(dof_handler, quadrature, kernel, layer_models, points,
                              footing_active ? footing_constraints : constraints, elastic_matrix);
      ++n_factorisations;
      if (!elastic_solver.factorize(elastic_matrix)) return false;
      elastic_matrix_current = true;
    }
    step = 0.0;
    elastic_solver.solve(rhs, step);
    (footing_active ? footing_constraints : constraints).distribute(step);
    if (plain) anderson.clear();
    anderson.accelerate(solution, step);
    return true;
  }

  std::string non_finite_committed_value() const override {
    for (dealii::types::global_dof_index i = 0; i < committed_solution.size(); ++i)
      if (!std::isfinite(committed_solution(i)))
        return "displacement DoF " + std::to_string(i) + " = " + std::to_string(committed_solution(i)) + " m";
    return "";
  }
  void poison_committed_state() override { committed_solution(committed_solution.size() / 2) = std::nan(""); }

  void commit_iterate() override {
    previous_committed_solution = committed_solution;
    committed_solution = solution;
    points.commit();
    if (footing_active) {
      // Footing force by virtual work (5): F = −Σ_i v_i R_i with v the unit
      // virtual settlement. Summing R over the footing's own DoFs alone
      // misses the share of the hanging DoFs whose parents are footing
      // nodes (a refinement boundary meeting the footing): their R is the
      // force their fine cells transmit, condensed onto the parents by the
      // constraint weights (R_parent + Σ_h w_h R_h is the reaction).
      footing_force = -(footing_virtual_settlement * raw_residual);
    }
  }

  void start_footing() override { footing_reference = committed_solution; }

  void clear_state() override {
    committed_solution = 0.0;
    previous_committed_solution = 0.0;
    solution = 0.0;
    footing_reference = 0.0;
    points.clear();
  }

  void write_committed_state(core::CheckpointWriter& writer) const override {
    for (const dealii::Vector<double>* vector : {&committed_solution, &previous_committed_solution, &footing_reference})
      writer.put_vector(std::vector<double>(vector->begin(), vector->end()));
    points.write_committed(writer);
  }

  void read_committed_state(core::CheckpointReader& reader) override {
    for (dealii::Vector<double>* vector : {&committed_solution, &previous_committed_solution, &footing_reference}) {
      const std::vector<double> values = reader.get_vector<double>();
      if (values.size() != vector->size())
        throw core::CheckpointError("checkpoint of " + std::to_string(values.size()) + " DoFs, this mesh has " +
                                    std::to_string(vector->size()));
      std::copy(values.begin(), values.end(), vector->begin());
    }
    solution = committed_solution;
    points.read_committed(reader);
  }

  // --- results -----------------------------------------------------------------

  std::size_t n_cells() const override { return triangulation.n_active_cells(); }
  std::size_t n_dofs() const override { return dof_handler.n_dofs(); }
  unsigned n_ranks() const override { return 1; }
  std::string linear_solver_name() const override { return "UMFPACK"; }

  double increment_displacement() const override {
    dealii::Vector<double> difference = solution;
    difference -= committed_solution;
    return difference.linfty_norm();
  }
  double max_displacement(bool last_iterate) const override {
    const dealii::Vector<double>& u = last_iterate ? solution : committed_solution;
    const dealii::Quadrature<2> nodes(fe.base_element(0).get_unit_support_points());
    dealii::FEValues<2> values(fe, nodes, dealii::update_values);
    std::vector<dealii::Vector<double>> nodal(nodes.size(), dealii::Vector<double>(2));
    double largest = 0.0;
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      values.reinit(cell);
      values.get_function_values(u, nodal);
      for (const auto& value : nodal) largest = std::max(largest, value.l2_norm());
    }
    return largest;
  }

  core::Point displacement_at(const core::Point& point) const override {
    dealii::Vector<double> value(2);
    dealii::VectorTools::point_value(dof_handler, committed_solution, Point<2>(point.x, point.y), value);
    return {value(0), value(1)};
  }

  std::vector<QuadraturePointState> quadrature_states(bool last_iterate) const override {
    return points.states(last_iterate);
  }

  std::vector<ElastoplasticSolver::NodalDisplacement> nodal_displacements(bool failed_increment) const override {
    dealii::Vector<double> u = failed_increment ? solution : committed_solution;
    if (failed_increment) u -= committed_solution;
    return nodal_values(u);
  }

  std::vector<ElastoplasticSolver::NodalDisplacement> last_increment_displacements() const override {
    dealii::Vector<double> u = committed_solution;
    u -= previous_committed_solution;
    return nodal_values(u);
  }

  // Position and value of every node of the displacement field u.
  std::vector<ElastoplasticSolver::NodalDisplacement> nodal_values(const dealii::Vector<double>& u) const {
    std::vector<Point<2>> support_points(dof_handler.n_dofs());
    dealii::DoFTools::map_dofs_to_support_points(dealii::MappingQ1<2>(), dof_handler, support_points);
    std::vector<ElastoplasticSolver::NodalDisplacement> nodes;
    std::vector<bool> visited(dof_handler.n_dofs(), false);
    std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      cell->get_dof_indices(dofs);
      // Pair the x and y DoFs of each node (the same base-element index).
      for (unsigned i = 0; i < dofs.size(); ++i) {
        const auto [component, node] = fe.system_to_component_index(i);
        if (component != 0 || visited[dofs[i]]) continue;
        for (unsigned j = 0; j < dofs.size(); ++j)
          if (fe.system_to_component_index(j) == std::make_pair(1u, node)) {
            visited[dofs[i]] = true;
            const Point<2>& p = support_points[dofs[i]];
            nodes.push_back({{p[0], p[1]}, {u(dofs[i]), u(dofs[j])}});
            break;
          }
      }
    }
    return nodes;
  }

  void write_vtu(const std::filesystem::path& path, bool last_iterate) const override {
    const std::vector<QuadraturePointState> states = quadrature_states(last_iterate);
    const std::size_t n_cells = triangulation.n_active_cells();
    dealii::Vector<float> plastic_strain(n_cells), zone(n_cells), layer(n_cells), mean_stress(n_cells);
    for (std::size_t cell = 0; cell < n_cells; ++cell) {
      const CellFields fields = cell_fields(&states[cell * n_q], n_q);
      plastic_strain(cell) = fields.plastic_strain;
      zone(cell) = fields.zone;
      layer(cell) = fields.layer;
      mean_stress(cell) = fields.mean_stress;
    }
    dealii::DataOut<2> data_out;
    data_out.attach_dof_handler(dof_handler);
    const std::vector<std::string> names(2, "displacement");
    const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> interpretation(
        2, dealii::DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(last_iterate ? solution : committed_solution, names, dealii::DataOut<2>::type_dof_data,
                             interpretation);
    data_out.add_data_vector(plastic_strain, "equivalent_plastic_strain");
    data_out.add_data_vector(zone, "return_zone");
    data_out.add_data_vector(layer, "layer");
    data_out.add_data_vector(mean_stress, "mean_effective_stress");
    data_out.build_patches(setup.settings.degree);
    std::ostringstream out;
    data_out.write_vtu(out);
    core::write_file_atomically(path, out.str());
  }
};

// More than one rank in MPI_COMM_WORLD (under `mpirun -np N`, N > 1), or
// fem.parallel = "distributed": the distributed discretisation.
bool use_distributed(const ElastoplasticSetup& setup) {
  if (setup.settings.parallel == "serial") return false;
  if (setup.settings.parallel == "distributed") return true;
  int initialised = 0;
  MPI_Initialized(&initialised);
  return initialised && dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1;
}

}  // namespace

ElastoplasticSolver::ElastoplasticSolver(const core::Section& section, const ElastoplasticSetup& setup) {
  if (use_distributed(setup))
    impl_ = make_distributed_elastoplastic(section, setup, MPI_COMM_WORLD);
  else
    impl_ = std::make_unique<SerialElastoplastic>(section, setup);
  impl_->build_models(setup.strength_factor);
  impl_->setup_system();
}

ElastoplasticSolver::~ElastoplasticSolver() = default;

void ElastoplasticSolver::reset(double strength_factor) { impl_->reset(strength_factor); }
std::size_t ElastoplasticSolver::refine_where_plastic(double fraction) { return impl_->refine_where_plastic(fraction); }

LoadPathResult ElastoplasticSolver::advance(const LoadState& target, int n_increments) {
  return impl_->advance(target, n_increments);
}

LoadPathResult ElastoplasticSolver::reduce_strength(double strength_factor, int n_increments,
                                                    double smallest_increment) {
  return impl_->reduce_strength(strength_factor, n_increments, smallest_increment);
}

// The checkpoint of the committed state: the sizes it belongs to, the load,
// the factors and the footing, then the discretisation's part.
void ElastoplasticSolver::write_state(core::CheckpointWriter& writer) const {
  writer.put<std::uint64_t>(impl_->n_dofs());
  writer.put<std::uint64_t>(impl_->n_cells());
  writer.put<std::uint32_t>(impl_->n_ranks());
  writer.put(impl_->committed_load);
  writer.put(impl_->committed_factor);
  writer.put<std::uint8_t>(impl_->footing_active);
  writer.put(impl_->footing_force);
  impl_->write_committed_state(writer);
}

void ElastoplasticSolver::read_state(core::CheckpointReader& reader) {
  const auto n_dofs = reader.get<std::uint64_t>();
  const auto n_cells = reader.get<std::uint64_t>();
  const auto n_ranks = reader.get<std::uint32_t>();
  if (n_dofs != impl_->n_dofs() || n_cells != impl_->n_cells() || n_ranks != impl_->n_ranks())
    throw core::CheckpointError("checkpoint of " + std::to_string(n_cells) + " cells, " + std::to_string(n_dofs) +
                                " DoFs on " + std::to_string(n_ranks) + " rank(s); this run has " +
                                std::to_string(impl_->n_cells()) + " cells, " + std::to_string(impl_->n_dofs()) +
                                " DoFs on " + std::to_string(impl_->n_ranks()) +
                                " (not the same case, mesh or number of MPI ranks)");
  impl_->committed_load = reader.get<LoadState>();
  const double factor = reader.get<double>();
  if (factor != impl_->model_factor) impl_->build_models(factor);
  impl_->committed_factor = factor;
  impl_->footing_active = reader.get<std::uint8_t>() != 0;
  impl_->footing_force = reader.get<double>();
  impl_->elastic_matrix_current = false;
  impl_->read_committed_state(reader);
}

double ElastoplasticSolver::strength_factor() const { return impl_->committed_factor; }
std::size_t ElastoplasticSolver::n_cells() const { return impl_->n_cells(); }
std::size_t ElastoplasticSolver::n_dofs() const { return impl_->n_dofs(); }
unsigned ElastoplasticSolver::n_ranks() const { return impl_->n_ranks(); }
const LoadState& ElastoplasticSolver::load() const { return impl_->committed_load; }

double ElastoplasticSolver::max_displacement(bool last_iterate) const {
  return impl_->max_displacement(last_iterate);
}

core::Point ElastoplasticSolver::displacement_at(const core::Point& point) const {
  return impl_->displacement_at(point);
}

double ElastoplasticSolver::footing_force() const { return impl_->footing_force; }

ElastoplasticSolver::LinearSolverStatistics ElastoplasticSolver::linear_solver_statistics() const {
  return {impl_->n_factorisations, impl_->linear_solver_name()};
}

std::vector<QuadraturePointState> ElastoplasticSolver::quadrature_states(bool last_iterate) const {
  return impl_->quadrature_states(last_iterate);
}

std::vector<ElastoplasticSolver::NodalDisplacement> ElastoplasticSolver::nodal_displacements(
    bool failed_increment) const {
  return impl_->nodal_displacements(failed_increment);
}

std::vector<ElastoplasticSolver::NodalDisplacement> ElastoplasticSolver::last_increment_displacements() const {
  return impl_->last_increment_displacements();
}

void ElastoplasticSolver::write_vtu(const std::filesystem::path& path, bool last_iterate) const {
  impl_->write_vtu(path, last_iterate);
}

}  // namespace slopelab::fem
