// The elasto-plastic analysis on a distributed mesh (fem/mechanics/elastoplastic_impl.h),
// for `mpirun -np N slopelab srm|footing --solver fem`: the equations and
// the algorithm of fem/mechanics/elastoplastic_solver.cc, the same per-cell kernel
// (fem/mechanics/elastoplastic_kernel.h) and the same load path
// (fem/mechanics/elastoplastic_path.cc); what differs is where the data lives, in the
// layout of deal.II's step-40 and step-42 (elasto-plasticity on p4est):
//  - the section mesh (fem/mesh/section_mesh.h) is the coarse mesh of a
//    parallel::distributed::Triangulation on every rank; the refinement
//    zones flag the locally owned cells; p4est gives each rank a share of
//    the cells (the mesh does not depend on the number of ranks);
//  - each rank owns a contiguous range of DoFs; vectors are Trilinos
//    vectors of the owned DoFs, and the cell loops read a ghosted copy
//    (owned + the DoFs of the neighbouring cells); the constraints (fixed
//    base, rollers, hanging nodes, footing) are built on the locally
//    relevant DoFs;
//  - the quadrature-point history lives with the locally owned cells, in
//    the order of the cell loop (step-42 keeps it per cell likewise);
//  - the tangent (non-symmetric when ψ ≠ φ) is a Trilinos matrix solved by
//    a distributed direct solver, MUMPS through Amesos (KLU where Trilinos
//    lacks MUMPS), so that 1 and N ranks agree to round-off; as with
//    ReusableUmfpack in the serial solver, the symbolic analysis of the fixed
//    sparsity pattern is done once and only the numeric LU repeated;
//  - every number the load path reads is reduced over the ranks (norms,
//    the footing force (5), admissibility of the stress updates, the
//    largest displacement), so that all ranks take the same decisions.
#include <deal.II/base/index_set.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Epetra_LinearProblem.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "fem/seepage/anderson_mixing.h"
#include "fem/mechanics/elastoplastic_impl.h"
#include "fem/mechanics/elastoplastic_kernel.h"
#include "fem/mechanics/footing_constraints.h"
#include "fem/mesh/section_mesh.h"

namespace slopelab::fem {

using dealii::Point;

namespace {

using Vector = dealii::TrilinosWrappers::MPI::Vector;

// An Amesos direct solver on one Trilinos matrix whose values change and
// whose pattern does not (the distributed counterpart of ReusableUmfpack in
// fem/mechanics/elastoplastic_solver.cc): the symbolic analysis (ordering) of the
// first factorisation kept, a numeric LU each time. `what` names the
// matrix in the error message.
class ReusableAmesos {
 public:
  explicit ReusableAmesos(std::string what) : what_(std::move(what)) {}

  // False when the numeric factorisation fails (the matrix is singular);
  // MUMPS reports that on every rank.
  bool factorize(const dealii::TrilinosWrappers::SparseMatrix& matrix, const std::string& solver_type) {
    if (!solver_) {
      problem_.SetOperator(const_cast<Epetra_CrsMatrix*>(&matrix.trilinos_matrix()));
      solver_.reset(Amesos().Create(solver_type, problem_));
      if (!solver_) throw std::runtime_error("Trilinos Amesos has no " + solver_type);
      if (solver_->SymbolicFactorization() != 0)
        throw std::runtime_error(solver_type + ": symbolic analysis of the " + what_ + " failed");
    }
    return solver_->NumericFactorization() == 0;
  }

  // Drops the solver (its symbolic analysis belongs to the old pattern).
  void forget() { solver_.reset(); }

  // x = A⁻¹ rhs with the last factorisation; false when the solve fails or
  // gives no finite x.
  bool solve(Vector& rhs, Vector& x) {
    problem_.SetLHS(&x.trilinos_vector());
    problem_.SetRHS(&rhs.trilinos_vector());
    return solver_->Solve() == 0 && std::isfinite(x.l2_norm());
  }

 private:
  std::string what_;
  Epetra_LinearProblem problem_;
  std::unique_ptr<Amesos_BaseSolver> solver_;
};

class DistributedElastoplastic final : public ElastoplasticSolver::Impl {
 public:
  DistributedElastoplastic(const core::Section& section_, const ElastoplasticSetup& setup_, MPI_Comm communicator_)
      : Impl(section_, setup_),
        communicator(communicator_),
        triangulation(communicator_),
        fe(dealii::FE_Q<2>(setup_.settings.degree), 2),
        quadrature(setup_.settings.integration == "reduced" ? setup_.settings.degree : setup_.settings.degree + 1),
        face_quadrature(setup_.settings.degree + 1),
        n_q(quadrature.size()),
        kernel(fe, quadrature.size(), setup_.settings.degree, setup_.settings.integration == "bbar") {
    // MUMPS: a distributed multifrontal LU; KLU gathers the matrix on one rank.
    solver_type = Amesos().Query("Amesos_Mumps") ? "Amesos_Mumps" : "Amesos_Klu";
  }

  MPI_Comm communicator;
  dealii::parallel::distributed::Triangulation<2> triangulation;
  dealii::FESystem<2> fe;
  dealii::DoFHandler<2> dof_handler;
  dealii::QGauss<2> quadrature;
  dealii::QGauss<1> face_quadrature;
  unsigned n_q;
  CellKernel kernel;
  std::string solver_type;

  dealii::IndexSet owned, relevant;
  dealii::AffineConstraints<double> constraints;            // base, sides, hanging nodes (homogeneous)
  dealii::AffineConstraints<double> footing_constraints;    // the same plus the footing DoFs
  dealii::AffineConstraints<double> predictor_constraints;  // footing_constraints with the settlement increment
  bool using_predictor = false;
  // The footing DoFs this rank sees (locally relevant); written where owned.
  std::vector<dealii::types::global_dof_index> footing_x_dofs, footing_y_dofs;

  dealii::TrilinosWrappers::SparseMatrix matrix;
  // The direct solver on `matrix` (the same Epetra matrix throughout: its
  // values change, its pattern does not), symbolic analysis kept.
  ReusableAmesos direct_solver{"tangent"};
  // The elastic-stiffness iterations (as in the serial solver): K_e on the
  // same pattern and its own direct solver.
  dealii::TrilinosWrappers::SparseMatrix elastic_matrix;
  ReusableAmesos elastic_solver{"elastic matrix"};
  AndersonMixing<Vector> anderson{anderson_depth};
  // Owned entries (the vectors of the serial solver, distributed).
  Vector external_force, external_force_condensed, rhs, raw_residual, solution, committed_solution, step, trial,
      footing_reference, footing_virtual_settlement;
  Vector previous_committed_solution;  // before the last commit (last_increment_displacements)
  mutable Vector ghosted;  // owned + ghost entries, read by the cell loops

  // Per quadrature point of the locally owned cells, in cell-loop order
  // (owned cell k, point q at k × n_q + q).
  QuadraturePointStore points;

  unsigned rank() const { return dealii::Utilities::MPI::this_mpi_process(communicator); }

  // --- set-up --------------------------------------------------------------

  void setup_system() override {
    build_section_mesh(section, setup.settings.mesh_size, triangulation, setup.side_points);
    refine_zones(triangulation, setup.refinements);
    setup_dofs();
  }

  dealii::Triangulation<2>& mesh() override { return triangulation; }
  const QuadraturePointStore& quadrature_points() const override { return points; }
  MPI_Comm mpi_communicator() const override { return communicator; }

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
    owned = dof_handler.locally_owned_dofs();
    dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);

    // Fixed base, rollers (u_x = 0) on both sides; hanging nodes first (as
    // in the serial solver).
    for (dealii::AffineConstraints<double>* target : {&constraints, &footing_constraints}) {
      target->clear();
      target->reinit(relevant);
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

    for (Vector* vector : {&external_force, &external_force_condensed, &rhs, &raw_residual, &solution,
                           &committed_solution, &previous_committed_solution, &step, &trial, &footing_reference, &footing_virtual_settlement})
      vector->reinit(owned, communicator);
    ghosted.reinit(owned, relevant, communicator);
    for (const auto dof : footing_y_dofs)
      if (owned.is_element(dof)) footing_virtual_settlement[dof] = 1.0;
    footing_virtual_settlement.compress(dealii::VectorOperation::insert);
    constraints.distribute(footing_virtual_settlement);  // hanging DoFs from their parents

    // The sparsity pattern of step-40: rows of the relevant DoFs, sent to
    // their owners; as in the serial solver, the constrained DoFs kept.
    dealii::DynamicSparsityPattern pattern(relevant);
    dealii::DoFTools::make_sparsity_pattern(dof_handler, pattern, constraints, true);
    dealii::SparsityTools::distribute_sparsity_pattern(pattern, owned, communicator, relevant);
    matrix.reinit(owned, owned, pattern, communicator);
    elastic_matrix.reinit(owned, owned, pattern, communicator);

    points.resize(triangulation.n_locally_owned_active_cells(), n_q);
    assemble_external_force();
  }

  // F_ext of (3) at λ = 1 over the owned cells; the condensed copy (loads
  // on hanging DoFs moved to their parents, constrained entries dropped)
  // by the constraints' distribute_local_to_global, which is what
  // condense() does to the serial vector.
  void assemble_external_force() {
    dealii::FEValues<2> fe_values(fe, quadrature, external_force_flags());
    dealii::FEFaceValues<2> face_values(fe, face_quadrature, external_force_face_flags());
    const unsigned n_local = fe.n_dofs_per_cell();
    dealii::Vector<double> local(n_local);
    std::vector<dealii::types::global_dof_index> dofs(n_local);
    std::size_t k = 0;
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      points.layer(k) = cell->material_id();
      cell_external_force(section, setup, fe_values, face_values, cell, local, points.cell_points(k++));
      cell->get_dof_indices(dofs);
      external_force.add(dofs, local);
      constraints.distribute_local_to_global(local, dofs, external_force_condensed);
    }
    external_force.compress(dealii::VectorOperation::add);
    external_force_condensed.compress(dealii::VectorOperation::add);
  }

  // --- assembly --------------------------------------------------------------

  const dealii::AffineConstraints<double>& active_constraints() const {
    return using_predictor ? predictor_constraints : footing_active ? footing_constraints : constraints;
  }

  // R(u) of (3) at load factor λ (and the tangent) over the owned cells, as
  // the serial assemble(); ‖R‖ over the free DoFs of all ranks.
  double assemble(const Vector& u, double gravity, bool with_matrix) {
    const dealii::AffineConstraints<double>& active = active_constraints();
    const dealii::FEValuesExtractors::Vector displacement(0);
    dealii::FEValues<2> fe_values(fe, quadrature, kernel.update_flags());
    const unsigned n_local = fe.n_dofs_per_cell();
    std::vector<dealii::types::global_dof_index> dofs(n_local);
    std::vector<dealii::SymmetricTensor<2, 2>> strains(n_q);
    dealii::Vector<double> internal_force(n_local);
    ghosted = u;
    if (with_matrix) matrix = 0.0;
    rhs = 0.0;
    raw_residual = 0.0;
    bool admissible = true;
    std::size_t k = 0;
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      fe_values.reinit(cell);
      fe_values[displacement].get_function_symmetric_gradients(ghosted, strains);
      cell->get_dof_indices(dofs);
      const ConstitutiveModel& model = *layer_models[points.layer(k)];
      if (!kernel.assemble(fe_values, cell->center(), cell->diameter(), strains, model, points.cell_states(k++),
                           with_matrix))
        admissible = false;
      for (unsigned i = 0; i < n_local; ++i) internal_force(i) = -kernel.local_rhs(i);
      raw_residual.add(dofs, internal_force);  // F_ext is added below
      if (with_matrix)
        active.distribute_local_to_global(kernel.local_matrix, kernel.local_rhs, dofs, matrix, rhs);
      else
        active.distribute_local_to_global(kernel.local_rhs, dofs, rhs);
    }
    if (with_matrix) matrix.compress(dealii::VectorOperation::add);
    rhs.compress(dealii::VectorOperation::add);
    raw_residual.compress(dealii::VectorOperation::add);
    // −R = λ F_ext − F_int on the free DoFs; R everywhere for the reactions
    // (owned entries, in the order of `owned`).
    double* r = raw_residual.begin();
    double* minus_r = rhs.begin();
    const double* f = external_force.begin();
    const double* f_condensed = external_force_condensed.begin();
    for (std::size_t i = 0; i < owned.n_elements(); ++i) {
      r[i] -= gravity * f[i];
      if (!active.is_constrained(owned.nth_index_in_set(i))) minus_r[i] += gravity * f_condensed[i];
    }
    trial_admissible = dealii::Utilities::MPI::min(admissible ? 1 : 0, communicator) == 1;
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

  double force_scale(double gravity) const override {
    const double* r = raw_residual.begin();
    const double* f = external_force.begin();
    double internal = 0.0;
    for (std::size_t i = 0; i < owned.n_elements(); ++i) {
      const double f_int = r[i] + gravity * f[i];
      internal += f_int * f_int;
    }
    internal = dealii::Utilities::MPI::sum(internal, communicator);
    return std::max({gravity * external_force.l2_norm(), std::sqrt(internal), 1e-30});
  }

  void set_footing_displacement(double settlement) override {
    for (const auto dof : footing_y_dofs)
      if (owned.is_element(dof)) solution[dof] = footing_reference[dof] - settlement;
    for (const auto dof : footing_x_dofs)
      if (owned.is_element(dof)) solution[dof] = static_cast<double>(footing_reference[dof]);
    solution.compress(dealii::VectorOperation::insert);
    // As in the serial solver: the hanging nodes next to the footing and the
    // 8-node cells' centres follow it.
    constraints.distribute(solution);
  }

  // The predictor step of the serial solver (footing_predictor there).
  bool footing_predictor(const LoadState& target) override {
    // With the increment, and the DoFs tied to footing DoFs following it
    // (fem/mechanics/footing_constraints.h).
    const double increment = target.settlement - committed_load.settlement;
    predictor_constraints.clear();
    predictor_constraints.reinit(relevant);
    close_footing_increment(constraints, footing_y_dofs, footing_x_dofs, increment, predictor_constraints);
    using_predictor = true;
    assemble(solution, target.gravity, true);
    using_predictor = false;
    if (!factorize_and_solve()) return false;
    predictor_constraints.distribute(step);
    solution += step;
    return true;
  }

  // K δ = rhs by the distributed direct solver: the symbolic analysis
  // (ordering) of the first tangent kept, a numeric LU of every tangent.
  // False when the factorisation fails or gives no finite step (K
  // singular: a mechanism has formed); MUMPS reports that on every rank.
  bool factorize_and_solve() {
    step = 0.0;
    ++n_factorisations;
    return direct_solver.factorize(matrix, solver_type) && direct_solver.solve(rhs, step);
  }

  bool solve_newton_step() override {
    if (!factorize_and_solve()) return false;
    (footing_active ? footing_constraints : constraints).distribute(step);
    return true;
  }

  bool solve_elastic_step(bool plain) override {
    if (!elastic_matrix_current) {
      assemble_elastic_matrix(dof_handler, quadrature, kernel, layer_models, points,
                              footing_active ? footing_constraints : constraints, elastic_matrix);
      ++n_factorisations;
      if (!elastic_solver.factorize(elastic_matrix, solver_type)) return false;
      elastic_matrix_current = true;
    }
    step = 0.0;
    if (!elastic_solver.solve(rhs, step)) return false;
    (footing_active ? footing_constraints : constraints).distribute(step);
    if (plain) anderson.clear();
    anderson.accelerate(solution, step);
    return true;
  }

  std::string non_finite_committed_value() const override {
    std::string local;
    for (const auto i : owned)
      if (!std::isfinite(committed_solution(i))) {
        local = "displacement DoF " + std::to_string(i) + " = " + std::to_string(committed_solution(i)) + " m";
        break;
      }
    const bool any = dealii::Utilities::MPI::logical_or(!local.empty(), communicator);
    if (any && local.empty()) return "displacement not finite (a DoF of another MPI rank)";
    return local;
  }
  void poison_committed_state() override {
    if (owned.n_elements() > 0) committed_solution(owned.nth_index_in_set(owned.n_elements() / 2)) = std::nan("");
    committed_solution.compress(dealii::VectorOperation::insert);
  }

  void commit_iterate() override {
    previous_committed_solution = committed_solution;
    committed_solution = solution;
    points.commit();
    if (footing_active) footing_force = -(footing_virtual_settlement * raw_residual);  // (5), over all ranks
  }

  void start_footing() override { footing_reference = committed_solution; }

  void clear_state() override {
    committed_solution = 0.0;
    previous_committed_solution = 0.0;
    solution = 0.0;
    footing_reference = 0.0;
    points.clear();
  }

  // This rank's owned entries (in the order of `owned`) and its cells' points.
  void write_committed_state(core::CheckpointWriter& writer) const override {
    for (const Vector* vector : {&committed_solution, &previous_committed_solution, &footing_reference})
      writer.put_vector(std::vector<double>(vector->begin(), vector->end()));
    points.write_committed(writer);
  }

  void read_committed_state(core::CheckpointReader& reader) override {
    for (Vector* vector : {&committed_solution, &previous_committed_solution, &footing_reference}) {
      const std::vector<double> values = reader.get_vector<double>();
      if (values.size() != owned.n_elements())
        throw core::CheckpointError("checkpoint of " + std::to_string(values.size()) +
                                    " DoFs on this rank, this partition gives it " +
                                    std::to_string(owned.n_elements()));
      std::copy(values.begin(), values.end(), vector->begin());
    }
    solution = committed_solution;
    points.read_committed(reader);
  }

  // --- results (collective: every rank calls them and gets the same answer,
  // except quadrature_states, which is this rank's) --------------------------

  std::size_t n_cells() const override { return triangulation.n_global_active_cells(); }
  std::size_t n_dofs() const override { return dof_handler.n_dofs(); }
  unsigned n_ranks() const override { return dealii::Utilities::MPI::n_mpi_processes(communicator); }
  std::string linear_solver_name() const override { return solver_type; }

  double increment_displacement() const override {
    Vector difference = solution;
    difference -= committed_solution;
    return difference.linfty_norm();
  }
  double max_displacement(bool last_iterate) const override {
    ghosted = last_iterate ? solution : committed_solution;
    const dealii::Quadrature<2> nodes(fe.base_element(0).get_unit_support_points());
    dealii::FEValues<2> values(fe, nodes, dealii::update_values);
    std::vector<dealii::Vector<double>> nodal(nodes.size(), dealii::Vector<double>(2));
    double largest = 0.0;
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      values.reinit(cell);
      values.get_function_values(ghosted, nodal);
      for (const auto& value : nodal) largest = std::max(largest, value.l2_norm());
    }
    return dealii::Utilities::MPI::max(largest, communicator);
  }

  // From the lowest rank that owns a cell around the point.
  core::Point displacement_at(const core::Point& point) const override {
    ghosted = committed_solution;
    dealii::Vector<double> value(2);
    bool found = false;
    try {
      dealii::VectorTools::point_value(dof_handler, ghosted, Point<2>(point.x, point.y), value);
      found = true;
    } catch (...) {
      // not in a cell of this rank
    }
    const unsigned n = n_ranks();
    const unsigned source = dealii::Utilities::MPI::min(found ? rank() : n, communicator);
    if (source == n)
      throw std::invalid_argument("displacement_at: the point (" + std::to_string(point.x) + ", " +
                                  std::to_string(point.y) + ") lies in no cell of the mesh");
    double u[2] = {value(0), value(1)};
    MPI_Bcast(u, 2, MPI_DOUBLE, static_cast<int>(source), communicator);
    return {u[0], u[1]};
  }

  std::vector<QuadraturePointState> quadrature_states(bool last_iterate) const override {
    return points.states(last_iterate);
  }

  // The owned nodes of every rank (the x and y DoFs of a node have the same
  // owner), gathered on all ranks in rank order.
  std::vector<ElastoplasticSolver::NodalDisplacement> nodal_displacements(bool failed_increment) const override {
    Vector u(committed_solution);
    if (failed_increment) {
      u = solution;
      u -= committed_solution;
    }
    return nodal_values(u);
  }

  std::vector<ElastoplasticSolver::NodalDisplacement> last_increment_displacements() const override {
    Vector u(committed_solution);
    u -= previous_committed_solution;
    return nodal_values(u);
  }

  // Position and value of every owned node of u, gathered on all ranks.
  std::vector<ElastoplasticSolver::NodalDisplacement> nodal_values(const Vector& u) const {
    ghosted = u;
    std::map<dealii::types::global_dof_index, Point<2>> support_points;
    dealii::DoFTools::map_dofs_to_support_points(dealii::MappingQ1<2>(), dof_handler, support_points);
    std::vector<double> packed;  // x, y, u_x, u_y per node
    std::set<dealii::types::global_dof_index> visited;
    std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      cell->get_dof_indices(dofs);
      for (unsigned i = 0; i < dofs.size(); ++i) {
        const auto [component, node] = fe.system_to_component_index(i);
        if (component != 0 || !owned.is_element(dofs[i]) || !visited.insert(dofs[i]).second) continue;
        for (unsigned j = 0; j < dofs.size(); ++j)
          if (fe.system_to_component_index(j) == std::make_pair(1u, node)) {
            const Point<2>& p = support_points.at(dofs[i]);
            packed.insert(packed.end(), {p[0], p[1], ghosted[dofs[i]], ghosted[dofs[j]]});
            break;
          }
      }
    }
    std::vector<ElastoplasticSolver::NodalDisplacement> nodes;
    for (const std::vector<double>& part : dealii::Utilities::MPI::all_gather(communicator, packed))
      for (std::size_t k = 0; k + 3 < part.size(); k += 4)
        nodes.push_back({{part[k], part[k + 1]}, {part[k + 2], part[k + 3]}});
    return nodes;
  }

  // One .vtu file for the whole mesh, written by all ranks together (MPI
  // I/O) under a temporary name that rank 0 then renames (atomic).
  void write_vtu(const std::filesystem::path& path, bool last_iterate) const override {
    ghosted = last_iterate ? solution : committed_solution;
    const std::vector<QuadraturePointState> states = quadrature_states(last_iterate);
    const std::size_t n_local_cells = triangulation.n_active_cells();  // this rank's, ghosts and artificial included
    dealii::Vector<float> plastic_strain(n_local_cells), zone(n_local_cells), layer(n_local_cells),
        mean_stress(n_local_cells), subdomain(n_local_cells);
    std::size_t k = 0;
    for (const auto& cell : triangulation.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      const CellFields fields = cell_fields(&states[k++ * n_q], n_q);
      const auto index = cell->active_cell_index();
      plastic_strain(index) = fields.plastic_strain;
      zone(index) = fields.zone;
      layer(index) = fields.layer;
      mean_stress(index) = fields.mean_stress;
      subdomain(index) = static_cast<float>(rank());
    }
    dealii::DataOut<2> data_out;
    data_out.attach_dof_handler(dof_handler);
    const std::vector<std::string> names(2, "displacement");
    const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> interpretation(
        2, dealii::DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(ghosted, names, dealii::DataOut<2>::type_dof_data, interpretation);
    data_out.add_data_vector(plastic_strain, "equivalent_plastic_strain");
    data_out.add_data_vector(zone, "return_zone");
    data_out.add_data_vector(layer, "layer");
    data_out.add_data_vector(mean_stress, "mean_effective_stress");
    data_out.add_data_vector(subdomain, "mpi_rank");
    data_out.build_patches(setup.settings.degree);
    const std::string temporary = path.string() + ".partial";
    data_out.write_vtu_in_parallel(temporary, communicator);
    if (rank() == 0) std::filesystem::rename(temporary, path);
    MPI_Barrier(communicator);
  }
};

}  // namespace

std::unique_ptr<ElastoplasticSolver::Impl> make_distributed_elastoplastic(const core::Section& section,
                                                                          const ElastoplasticSetup& setup,
                                                                          MPI_Comm communicator) {
  return std::make_unique<DistributedElastoplastic>(section, setup, communicator);
}

}  // namespace slopelab::fem
