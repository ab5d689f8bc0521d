// Plane-strain elasto-plastic analysis of the section (issue 7).
//
// What it solves. Quasi-static equilibrium of the soil skeleton in effective
// stress (Terzaghi), tension positive, pore pressure u positive in
// compression:
//   ∇·(σ' − u 1) + b = 0 in Ω,  b = (0, −γ)  (γ: total unit weight),   (1)
//   σ' = D : (ε(v) − ε^p),  ε^p from the return mapping of the chosen
//   model (fem/mohr_coulomb.h, fem/drucker_prager_plane_strain.h),   (2)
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
// Discretisation. FE_Q(p)² on the section mesh (fem/section_mesh.h:
// triangles split into quadrilaterals, material id = layer), p = 2 by
// default — quadratic elements do not lock under the isochoric plastic flow
// of ψ = 0 (Sloan & Randolph 1982 for the linear-element counter-example);
// Gauss quadrature with p + 1 points per direction; one committed history
// (ε^p, ε̄^p) per quadrature point (step-42 keeps its history likewise).
//
// Algorithm (de Souza Neto et al. 2008 §4.2, Box 4.2). The load path is cut
// into increments; in each, Newton's method on (3) with the consistent
// tangent K = ∫ Bᵀ D_alg B dΩ, which the return mappings provide, so that
// the iterations converge quadratically near the solution. A backtracking
// line search halves the Newton step until ‖R‖ decreases (Armijo), which
// keeps the iterations from overshooting where whole zones yield at once. An
// increment that does not converge within max_iterations is halved (at most
// max_cutbacks times); failing at the smallest increment is the
// non-convergence that strength reduction reads as collapse (Griffiths &
// Lane 1999). The linear systems (non-symmetric when ψ ≠ φ) are solved by
// UMFPACK, whose symbolic analysis of the fixed sparsity pattern is done
// once (ReusableUmfpack); the line search assembles the tangent only with
// the full step (and again at a shorter step that is taken).
//
// Quadrature: Gauss (p+1)² by default, or p² (`integration = "reduced"`,
// Griffiths & Lane's 8-node elements with 2 × 2 points), which does not lock
// under isochoric plastic flow (φ = 0 Tresca footing).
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
#include "fem/elastoplastic_solver.h"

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
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <umfpack.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

#include "core/output.h"
#include "fem/section_mesh.h"

namespace slopelab::fem {

using dealii::Point;
using dealii::SymmetricTensor;

namespace {

constexpr const char* analysis_name = "FE elasto-plastic analysis";

// The in-plane symmetric gradient as a 3D plane-strain tensor.
SymmetricTensor<2, 3> plane_strain(const SymmetricTensor<2, 2>& strain) {
  SymmetricTensor<2, 3> result;
  result[0][0] = strain[0][0];
  result[1][1] = strain[1][1];
  result[0][1] = strain[0][1];
  return result;
}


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

// B-bar (Hughes 1980; Nagtegaal, Parks & Rice 1974): the volumetric strain
// θ = ε_xx + ε_yy at the quadrature points of a cell is replaced by its L2
// projection Πθ onto the complete polynomials of degree p − 1 on the cell
// (P1 for FE_Q(2): 1, x, y), the deviatoric part is kept,
//   ε̄ = ε + ½ (Πθ − θ) I₂,   I₂ = e_x ⊗ e_x + e_y ⊗ e_y,                (4)
// so that ε̄_zz = 0 (plane strain) and tr ε̄ = Πθ. Plastic flow ties the
// volume change to the shear, ε̇_v = sin ψ |ε̇_1 − ε̇_3| (Mohr–Coulomb at
// the limit state): with all (p+1)² Gauss points that is 9 constraints per
// FE_Q(2) cell on about 8 free DoFs per cell of a large mesh, and the
// element locks — it carries too much load, for ψ = 0 (isochoric) as for
// ψ = φ (dilatant). The projection leaves dim P_{p−1} = 3 volumetric
// constraints per cell (the Q2–P1disc pair, inf–sup stable: Boffi, Brezzi
// & Fortin 2013 §8.6), and unlike p × p reduced integration it has no
// spurious zero-energy modes. Residual and tangent use B̄ consistently:
//   R_i = ∫ B̄_i : σ(ε̄) dΩ,   K_ij = ∫ B̄_i : D_alg : B̄_j dΩ,
//   B̄_i = B_i + ½ (Π(div N_i) − div N_i) I₂.
class VolumetricProjection {
 public:
  explicit VolumetricProjection(unsigned degree) {
    for (unsigned total = 0; total < degree; ++total)
      for (unsigned a = 0; a <= total; ++a) powers_.emplace_back(total - a, a);
  }

  // For the cell of `values` (quadrature points, JxW, gradients): the
  // projection matrix P(q, i) = Π(div N_i)(x_q) and the divergences
  // div N_i(x_q), for the n_local shape functions of the displacement.
  void reinit(const dealii::FEValues<2>& values, const dealii::FEValuesExtractors::Vector& displacement,
              const dealii::Point<2>& centre, double diameter) {
    const unsigned n_q = values.n_quadrature_points, n_local = values.dofs_per_cell, n_b = powers_.size();
    basis_.reinit(n_q, n_b);
    divergence_.reinit(n_q, n_local);
    projection_.reinit(n_q, n_local);
    dealii::FullMatrix<double> mass(n_b, n_b), moments(n_b, n_local), coefficients(n_b, n_local);
    for (unsigned q = 0; q < n_q; ++q) {
      // Monomials in coordinates scaled to the cell (conditioning of M).
      const dealii::Tensor<1, 2> r = (values.quadrature_point(q) - centre) / diameter;
      for (unsigned k = 0; k < n_b; ++k)
        basis_(q, k) = std::pow(r[0], powers_[k].first) * std::pow(r[1], powers_[k].second);
      for (unsigned i = 0; i < n_local; ++i) divergence_(q, i) = values[displacement].divergence(i, q);
      const double jxw = values.JxW(q);
      for (unsigned k = 0; k < n_b; ++k) {
        for (unsigned l = 0; l < n_b; ++l) mass(k, l) += basis_(q, k) * basis_(q, l) * jxw;
        for (unsigned i = 0; i < n_local; ++i) moments(k, i) += basis_(q, k) * divergence_(q, i) * jxw;
      }
    }
    mass.gauss_jordan();                       // M⁻¹
    inverse_mass_ = mass;
    mass.mmult(coefficients, moments);         // M⁻¹ ∫ φ_k div N_i
    basis_.mmult(projection_, coefficients);   // P = Φ M⁻¹ G
  }

  // Πθ at every quadrature point from θ at every quadrature point.
  void project(const std::vector<double>& theta, const dealii::FEValues<2>& values,
               std::vector<double>& projected) const {
    const unsigned n_q = theta.size(), n_b = powers_.size();
    std::vector<double> moments(n_b, 0.0), coefficients(n_b, 0.0);
    for (unsigned q = 0; q < n_q; ++q)
      for (unsigned k = 0; k < n_b; ++k) moments[k] += basis_(q, k) * theta[q] * values.JxW(q);
    for (unsigned k = 0; k < n_b; ++k)
      for (unsigned l = 0; l < n_b; ++l) coefficients[k] += inverse_mass_(k, l) * moments[l];
    projected.assign(n_q, 0.0);
    for (unsigned q = 0; q < n_q; ++q)
      for (unsigned k = 0; k < n_b; ++k) projected[q] += basis_(q, k) * coefficients[k];
  }

  // ½ (Π(div N_i) − div N_i) at x_q: the coefficient of I₂ in B̄_i − B_i.
  double correction(unsigned q, unsigned i) const { return 0.5 * (projection_(q, i) - divergence_(q, i)); }

 private:
  std::vector<std::pair<unsigned, unsigned>> powers_;  // x^a y^b, a + b < degree
  dealii::FullMatrix<double> basis_, divergence_, projection_, inverse_mass_;
};

// The in-plane identity I₂ as a 3D tensor.
SymmetricTensor<2, 3> in_plane_identity() {
  SymmetricTensor<2, 3> result;
  result[0][0] = result[1][1] = 1.0;
  return result;
}

}  // namespace

struct ElastoplasticSolver::Impl {
  const core::Section& section;
  ElastoplasticSetup setup;
  dealii::Triangulation<2> triangulation;
  dealii::FESystem<2> fe;
  dealii::DoFHandler<2> dof_handler;
  dealii::QGauss<2> quadrature;
  dealii::QGauss<1> face_quadrature;
  unsigned n_q = 0;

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
  bool footing_active = false;
  double footing_force = 0.0;

  dealii::SparsityPattern sparsity;
  dealii::SparseMatrix<double> matrix;
  ReusableUmfpack direct_solver;  // symbolic analysis of `sparsity` kept
  // Frozen-LU GMRES (the last LU preconditioning the next tangent) was
  // measured and removed: Griffiths & Lane example 1 at 36 570 DOFs had 2
  // GMRES solves in 284 Newton steps and took 389 s CPU against 375 s with
  // the direct solve alone; plastic zones change the tangent every iteration.
  long n_factorisations = 0;
  dealii::Vector<double> external_force;  // F_ext at λ = 1, every entry (reactions)
  dealii::Vector<double> external_force_condensed;  // the same with hanging-node loads moved to their parents
  dealii::Vector<double> rhs;             // −R, constrained entries zero
  dealii::Vector<double> raw_residual;    // R, every entry (reactions)
  dealii::Vector<double> solution, committed_solution;
  dealii::Vector<double> previous_committed_solution;  // before the last commit

  std::vector<std::unique_ptr<ConstitutiveModel>> layer_models;
  std::vector<std::size_t> cell_layer;
  std::vector<double> pore_pressure;  // Pa, per quadrature point, ≥ 0
  std::vector<core::Point> q_points;
  std::vector<double> q_weights;  // JxW per quadrature point (m²)
  std::vector<PlasticHistory> committed_history, trial_history;
  std::vector<StressTensor> committed_stress, trial_stress;
  std::vector<ReturnZone> committed_zone, trial_zone;
  LoadState committed_load;
  bool trial_admissible = true;
  // Strength increments that may still be halved are abandoned after this
  // many iterations when they are not converging fast enough
  // (solve_increment).
  static constexpr int strength_give_up_after = 8;
  // A halved increment that converged within this many iterations lets the
  // next one be twice as long again (follow_path).
  static constexpr int easy_increment_iterations = 6;
  double model_factor = 1.0;      // F of layer_models
  double committed_factor = 1.0;  // F of the committed state
  bool bbar = false;                // volumetric strain projected, (4)
  VolumetricProjection projection;  // of the cell being assembled

  Impl(const core::Section& section_, const ElastoplasticSetup& setup_)
      : section(section_),
        setup(setup_),
        fe(dealii::FE_Q<2>(setup_.settings.degree), 2),
        quadrature(setup_.settings.integration == "reduced" ? setup_.settings.degree : setup_.settings.degree + 1),
        face_quadrature(setup_.settings.degree + 1),
        bbar(setup_.settings.integration == "bbar"),
        projection(setup_.settings.degree) {}

  // --- set-up --------------------------------------------------------------

  void build_models(double strength_factor) {
    model_factor = strength_factor;
    layer_models.clear();
    for (std::size_t layer = 0; layer < section.n_layers(); ++layer) {
      const core::Material& material = section.layer_material(layer);
      const core::Strength strength = material.strength(analysis_name);
      const core::Stiffness stiffness = material.stiffness(analysis_name);
      SoilParameters soil;
      soil.youngs_modulus = stiffness.youngs_modulus;
      soil.poisson_ratio = stiffness.poisson_ratio;
      soil.cohesion = strength.cohesion;
      soil.friction_angle = strength.friction_angle;
      soil.dilatancy_angle = std::min(strength.dilatancy_angle, strength.friction_angle);
      layer_models.push_back(create_constitutive_model(setup.settings.model,
                                                       reduced_strength(soil, strength_factor)));
    }
  }

  // Local refinement (RefinementZone): cells whose centre lies within the
  // radius of the zone's segment.
  void refine_zones() {
    for (const RefinementZone& zone : setup.refinements) {
      const Point<2> a(zone.a.x, zone.a.y), b(zone.b.x, zone.b.y);
      const dealii::Tensor<1, 2> ab = b - a;
      const double length_squared = ab.norm_square();
      for (const auto& cell : triangulation.active_cell_iterators()) {
        const Point<2> centre = cell->center();
        const double t = length_squared > 0.0 ? std::clamp(((centre - a) * ab) / length_squared, 0.0, 1.0) : 0.0;
        if (centre.distance(a + t * ab) <= zone.radius) cell->set_refine_flag();
      }
      triangulation.execute_coarsening_and_refinement();
    }
  }

  void setup_system() {
    build_section_mesh(section, setup.settings.mesh_size, triangulation, setup.side_points);
    refine_zones();
    dof_handler.reinit(triangulation);
    dof_handler.distribute_dofs(fe);
    n_q = quadrature.size();

    // Fixed base, rollers (u_x = 0) on both sides.
    const dealii::FEValuesExtractors::Vector displacement(0);
    const dealii::ComponentMask horizontal = fe.component_mask(dealii::FEValuesExtractors::Scalar(0));
    const dealii::ComponentMask vertical = fe.component_mask(dealii::FEValuesExtractors::Scalar(1));
    for (dealii::AffineConstraints<double>* target : {&constraints, &footing_constraints}) {
      target->clear();
      // Hanging nodes first, so that a boundary value on a hanging node is
      // resolved through its parents.
      dealii::DoFTools::make_hanging_node_constraints(dof_handler, *target);
      dealii::VectorTools::interpolate_boundary_values(dof_handler, boundary_ids::base,
                                                       dealii::Functions::ZeroFunction<2>(2), *target);
      for (auto side : {boundary_ids::left, boundary_ids::right})
        dealii::VectorTools::interpolate_boundary_values(dof_handler, side, dealii::Functions::ZeroFunction<2>(2),
                                                         *target, horizontal);
    }
    if (setup.footing) {
      // The DoFs of the ground nodes under the footing.
      std::set<dealii::types::boundary_id> ground;
      const std::size_t n_segments = section.surface().vertices().size() - 1;
      for (std::size_t segment = 0; segment < n_segments; ++segment)
        ground.insert(boundary_ids::surface_segment(segment));
      std::vector<Point<2>> support_points(dof_handler.n_dofs());
      dealii::DoFTools::map_dofs_to_support_points(dealii::MappingQ1<2>(), dof_handler, support_points);
      const double tolerance = 1e-6 * setup.settings.mesh_size;
      for (const auto& [mask, list] : {std::pair{vertical, &footing_y_dofs}, std::pair{horizontal, &footing_x_dofs}}) {
        const dealii::IndexSet dofs = dealii::DoFTools::extract_boundary_dofs(dof_handler, mask, ground);
        for (const auto dof : dofs) {
          const double x = support_points[dof][0];
          if (x >= setup.footing->x_min - tolerance && x <= setup.footing->x_max + tolerance) list->push_back(dof);
        }
      }
      if (!setup.footing->rough) footing_x_dofs.clear();
      if (footing_y_dofs.empty())
        throw std::invalid_argument("the footing covers no mesh node of the ground (refine the mesh)");
      for (auto list : {&footing_x_dofs, &footing_y_dofs})
        for (const auto dof : *list)
          if (!footing_constraints.is_constrained(dof)) footing_constraints.add_line(dof);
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
    for (dealii::Vector<double>* vector : {&external_force, &external_force_condensed, &rhs, &raw_residual, &solution,
                                           &committed_solution, &previous_committed_solution, &footing_reference})
      vector->reinit(dof_handler.n_dofs());

    const std::size_t n_points = triangulation.n_active_cells() * n_q;
    committed_history.assign(n_points, {});
    trial_history.assign(n_points, {});
    committed_stress.assign(n_points, StressTensor());
    trial_stress.assign(n_points, StressTensor());
    committed_zone.assign(n_points, ReturnZone::elastic);
    trial_zone.assign(n_points, ReturnZone::elastic);
    pore_pressure.assign(n_points, 0.0);
    q_points.assign(n_points, {});
    q_weights.assign(n_points, 0.0);
    cell_layer.assign(triangulation.n_active_cells(), 0);
    assemble_external_force();
  }

  // F_ext of (3) at λ = 1: gravity, pore pressures, ponding and surcharge.
  void assemble_external_force() {
    const dealii::FEValuesExtractors::Vector displacement(0);
    dealii::FEValues<2> fe_values(fe, quadrature,
                                  dealii::update_values | dealii::update_gradients |
                                      dealii::update_quadrature_points | dealii::update_JxW_values);
    dealii::FEFaceValues<2> face_values(fe, face_quadrature,
                                        dealii::update_values | dealii::update_quadrature_points |
                                            dealii::update_normal_vectors | dealii::update_JxW_values);
    const unsigned n_local = fe.n_dofs_per_cell();
    dealii::Vector<double> local(n_local);
    std::vector<dealii::types::global_dof_index> dofs(n_local);
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      fe_values.reinit(cell);
      local = 0.0;
      const std::size_t layer = cell->material_id();
      cell_layer[cell->active_cell_index()] = layer;
      const double unit_weight = setup.body_force_scale * section.layer_material(layer).unit_weight;
      for (unsigned q = 0; q < n_q; ++q) {
        const std::size_t index = cell->active_cell_index() * n_q + q;
        const Point<2>& p = fe_values.quadrature_point(q);
        q_points[index] = {p[0], p[1]};
        q_weights[index] = fe_values.JxW(q);
        const double u_w =
            setup.water ? std::max(0.0, setup.water->pore_pressure({p[0], p[1]}, setup.time)) : 0.0;
        pore_pressure[index] = u_w;
        for (unsigned i = 0; i < n_local; ++i) {
          const dealii::Tensor<1, 2> v = fe_values[displacement].value(i, q);
          local(i) += (-unit_weight * v[1] + u_w * fe_values[displacement].divergence(i, q)) * fe_values.JxW(q);
        }
      }
      for (const unsigned face : cell->face_indices()) {
        if (!cell->face(face)->at_boundary() || cell->face(face)->boundary_id() < boundary_ids::surface_first)
          continue;
        face_values.reinit(cell, face);
        for (unsigned q = 0; q < face_quadrature.size(); ++q) {
          const Point<2>& p = face_values.quadrature_point(q);
          double pressure = 0.0;
          if (setup.water)
            pressure += setup.water_unit_weight *
                        setup.water->ponding_depth(p[0], section.surface_elevation(p[0]), setup.time);
          if (setup.footing) pressure += setup.footing->surcharge;
          if (pressure == 0.0) continue;
          for (unsigned i = 0; i < n_local; ++i)
            local(i) += -pressure * (face_values[displacement].value(i, q) * face_values.normal_vector(q)) *
                        face_values.JxW(q);
        }
      }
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
    dealii::FEValues<2> fe_values(fe, quadrature,
                                  dealii::update_gradients | dealii::update_JxW_values |
                                      (bbar ? dealii::update_quadrature_points : dealii::update_default));
    const unsigned n_local = fe.n_dofs_per_cell();
    dealii::FullMatrix<double> local_matrix(n_local, n_local);
    dealii::Vector<double> local_rhs(n_local);
    std::vector<dealii::types::global_dof_index> dofs(n_local);
    std::vector<SymmetricTensor<2, 2>> strains(n_q);
    std::vector<double> theta(n_q), projected_theta(n_q);
    const SymmetricTensor<2, 3> identity_2 = in_plane_identity();
    std::vector<std::array<double, 3>> shape_voigt(n_local), shape_stress_voigt(n_local);
    if (with_matrix) matrix = 0.0;
    rhs = 0.0;
    raw_residual = 0.0;
    trial_admissible = true;
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      fe_values.reinit(cell);
      fe_values[displacement].get_function_symmetric_gradients(u, strains);
      cell->get_dof_indices(dofs);
      local_matrix = 0.0;
      local_rhs = 0.0;
      const ConstitutiveModel& model = *layer_models[cell_layer[cell->active_cell_index()]];
      if (bbar) {
        projection.reinit(fe_values, displacement, cell->center(), cell->diameter());
        for (unsigned q = 0; q < n_q; ++q) theta[q] = dealii::trace(strains[q]);
        projection.project(theta, fe_values, projected_theta);
      }
      for (unsigned q = 0; q < n_q; ++q) {
        const std::size_t index = cell->active_cell_index() * n_q + q;
        SymmetricTensor<2, 3> strain = plane_strain(strains[q]);
        if (bbar) strain += 0.5 * (projected_theta[q] - theta[q]) * identity_2;  // ε̄ of (4)
        const StressUpdate update = model.update(strain, committed_history[index]);
        if (!update.converged) trial_admissible = false;
        trial_history[index] = update.history;
        trial_stress[index] = update.stress;
        trial_zone[index] = update.zone;
        const double jxw = fe_values.JxW(q);
        // In-plane Voigt form (plane strain: the zz, xz, yz components of
        // B_i vanish, so only these enter): e_i = (B_xx, B_yy, 2 B_xy),
        // s = (σ_xx, σ_yy, σ_xy), B_i : σ = e_i · s, and D : B_j in the same
        // components is D̃ e_j with D̃_ab = D_{a b} over the index pairs
        // (xx, yy, xy) — the 2 of 2 B_xy absorbs D_{a,xy} ε_xy + D_{a,yx} ε_yx.
        // The same products as the full 3D contractions, a fifth of the work.
        const double s_xx = update.stress[0][0], s_yy = update.stress[1][1], s_xy = update.stress[0][1];
        double tangent[3][3];
        if (with_matrix) {
          static constexpr unsigned pair[3][2] = {{0, 0}, {1, 1}, {0, 1}};
          for (unsigned a = 0; a < 3; ++a)
            for (unsigned b = 0; b < 3; ++b)
              tangent[a][b] = update.tangent[pair[a][0]][pair[a][1]][pair[b][0]][pair[b][1]];
        }
        for (unsigned i = 0; i < n_local; ++i) {
          const SymmetricTensor<2, 2> b_i = fe_values[displacement].symmetric_gradient(i, q);
          // B̄_i of (4): the correction is on the in-plane diagonal.
          const double c = bbar ? projection.correction(q, i) : 0.0;
          double* e = shape_voigt[i].data();
          e[0] = b_i[0][0] + c;
          e[1] = b_i[1][1] + c;
          e[2] = 2.0 * b_i[0][1];
          local_rhs(i) -= (e[0] * s_xx + e[1] * s_yy + e[2] * s_xy) * jxw;  // −F_int
          if (with_matrix) {
            double* d = shape_stress_voigt[i].data();
            for (unsigned a = 0; a < 3; ++a)
              d[a] = (tangent[a][0] * e[0] + tangent[a][1] * e[1] + tangent[a][2] * e[2]) * jxw;  // D̃ e_i JxW
          }
        }
        if (with_matrix)
          for (unsigned i = 0; i < n_local; ++i) {
            const double* e = shape_voigt[i].data();
            for (unsigned j = 0; j < n_local; ++j) {
              const double* d = shape_stress_voigt[j].data();
              local_matrix(i, j) += e[0] * d[0] + e[1] * d[1] + e[2] * d[2];  // B_i : D : B_j JxW
            }
          }
      }
      // F_ext is added globally below.
      for (unsigned i = 0; i < n_local; ++i) raw_residual(dofs[i]) -= local_rhs(i);
      if (with_matrix)
        active.distribute_local_to_global(local_matrix, local_rhs, dofs, matrix, rhs);
      else
        active.distribute_local_to_global(local_rhs, dofs, rhs);
    }
    // −R = λ F_ext − F_int on the free DoFs; R everywhere for the reactions.
    for (dealii::types::global_dof_index i = 0; i < rhs.size(); ++i) {
      raw_residual(i) -= gravity * external_force(i);
      if (!active.is_constrained(i)) rhs(i) += gravity * external_force_condensed(i);
    }
    return rhs.l2_norm();
  }

  // Scale for the convergence test ‖R‖ ≤ tol · scale: the external force and
  // the internal forces (which carry the reactions of a footing).
  double force_scale(double gravity) const {
    double internal = 0.0;
    for (dealii::types::global_dof_index i = 0; i < raw_residual.size(); ++i) {
      const double f_int = raw_residual(i) + gravity * external_force(i);
      internal += f_int * f_int;
    }
    return std::max({gravity * external_force.l2_norm(), std::sqrt(internal), 1e-30});
  }

  void set_footing_displacement(dealii::Vector<double>& u, double settlement) const {
    for (const auto dof : footing_y_dofs) u(dof) = footing_reference(dof) - settlement;
    for (const auto dof : footing_x_dofs) u(dof) = footing_reference(dof);
  }

  // --- one increment ---------------------------------------------------------

  // The first Newton step of a settlement increment (deal.II step-42 does
  // the same): from the committed state, K δ = −R with the increment Δs of
  // the footing DoFs as inhomogeneous constraints, so that −K_fc Δs moves
  // to the right-hand side and the settlement spreads into the soil through
  // the committed tangent. Setting the footing DoFs alone would strain one
  // row of elements by Δs / h, yield it all at once and cost Newton tens of
  // iterations and cut-backs per increment. False if the tangent is singular.
  bool apply_footing_predictor(const LoadState& target) {
    predictor_constraints.clear();
    predictor_constraints.copy_from(footing_constraints);
    const double increment = target.settlement - committed_load.settlement;
    for (const auto dof : footing_y_dofs)
      if (predictor_constraints.is_constrained(dof) && predictor_constraints.get_constraint_entries(dof)->empty())
        predictor_constraints.set_inhomogeneity(dof, -increment);
    using_predictor = true;
    assemble(solution, target.gravity, true);
    using_predictor = false;
    dealii::Vector<double> step(solution.size());
    if (!solve_newton_step(step)) return false;
    predictor_constraints.distribute(step);
    solution += step;
    return true;
  }

  // The Newton step K δ = rhs (= −R) by the sparse LU of the current
  // tangent (symbolic analysis reused). False when K is singular (a
  // mechanism has formed).
  bool solve_newton_step(dealii::Vector<double>& step) {
    step = 0.0;
    ++n_factorisations;
    if (!direct_solver.factorize(matrix)) return false;
    direct_solver.solve(rhs, step);
    return true;
  }

  // give_up_after > 0: an increment that may still be halved is abandoned
  // after that many iterations when its relative residual is still ≥ 100 ×
  // tolerance (hopeless: a halved increment is cheaper than the rest of the
  // budget). Every increment, the smallest included,
  // stops when the residual has stayed at least half the force scale for
  // three iterations after the fifth: the out-of-balance force is as large
  // as the load itself, which is a mechanism, not slow convergence
  // (Griffiths & Lane 1999 read the non-convergence as collapse).
  IncrementLog solve_increment(const LoadState& target, int give_up_after = 0) {
    IncrementLog log;
    log.target = target;
    const int max_iterations = setup.settings.max_iterations;
    const double tolerance = setup.settings.newton_tolerance;
    solution = committed_solution;
    if (footing_active && target.settlement != committed_load.settlement && !apply_footing_predictor(target))
      return log;  // singular tangent
    if (footing_active) set_footing_displacement(solution, target.settlement);
    double norm = assemble(solution, target.gravity, true);
    dealii::Vector<double> step(solution.size()), trial(solution.size());
    const dealii::AffineConstraints<double>& active = footing_active ? footing_constraints : constraints;
    for (int iteration = 0;; ++iteration) {
      const double scale = force_scale(target.gravity);
      log.relative_residual = norm / scale;
      log.residual_history.push_back(log.relative_residual);
      log.iterations = iteration;
      if (!std::isfinite(norm) || !trial_admissible) return log;
      if (log.relative_residual <= tolerance) {
        log.converged = true;
        return log;
      }
      if (iteration == max_iterations) return log;
      if (give_up_after > 0 && iteration >= give_up_after && hopeless(log.residual_history, tolerance))
        return log;
      if (diverged(log.residual_history)) return log;
      if (!solve_newton_step(step)) return log;  // singular tangent: a mechanism has formed
      active.distribute(step);  // homogeneous: constrained entries stay 0
      // Backtracking line search on ‖R‖ (Armijo with c = 1e-4).
      // Without a decrease, the best step tried is taken (the residual is only
      // piecewise smooth where quadrature points switch between elastic and
      // plastic, so no step may decrease it).
      // The tangent is assembled with the full step only; a shorter step
      // that is taken is assembled again with it.
      double alpha = 1.0, trial_norm = 0.0, best_alpha = 1.0, best_norm = HUGE_VAL;
      for (int backtrack = 0;; ++backtrack) {
        trial = solution;
        trial.add(alpha, step);
        trial_norm = assemble(trial, target.gravity, backtrack == 0);
        if (std::isfinite(trial_norm) && trial_norm < best_norm) best_norm = trial_norm, best_alpha = alpha;
        if ((std::isfinite(trial_norm) && trial_norm <= (1.0 - 1e-4 * alpha) * norm) || backtrack == 4) break;
        alpha *= 0.5;
      }
      if (best_alpha != alpha || alpha != 1.0) {
        trial = solution;
        trial.add(best_alpha, step);
        trial_norm = assemble(trial, target.gravity, true);
      }
      solution = trial;
      norm = trial_norm;
    }
  }

  // The give-up test of solve_increment for halvable increments. (A test on
  // the contraction rate as well — give up when the last four iterations'
  // rate would not reach the tolerance within max_iterations — was measured
  // and dropped: near collapse the residual hovers just above the tolerance
  // for several iterations and then converges, and giving up there moved the
  // Griffiths & Lane FOS from 1.367 to 1.355.)
  static bool hopeless(const std::vector<double>& history, double tolerance) {
    return history.back() >= 100.0 * tolerance;
  }

  // The mechanism test of solve_increment.
  static bool diverged(const std::vector<double>& history) {
    constexpr std::size_t first = 5, span = 3;
    if (history.size() < first + span + 1) return false;
    for (std::size_t k = history.size() - span; k < history.size(); ++k)
      if (history[k] < 0.5) return false;
    return true;
  }

  void commit(const LoadState& load) {
    previous_committed_solution = committed_solution;
    committed_solution = solution;
    committed_history = trial_history;
    committed_stress = trial_stress;
    committed_zone = trial_zone;
    committed_load = load;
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

  // The load and the strength factor at a fraction of a path.
  struct PathPoint {
    LoadState load;
    double strength_factor = 1.0;
  };

  // Follows a path from the committed state (fraction 0) to fraction 1 in
  // n_increments equal increments, each solved by solve_increment; an
  // increment that does not converge is halved, at most max_cutbacks
  // times. Commits every converged increment.
  // `smallest` (a fraction of the path) overrides the smallest increment
  // 1 / (n_increments 2^max_cutbacks) when positive.
  LoadPathResult follow_path(int n_increments, const std::function<PathPoint(double)>& point_at,
                             double smallest = 0.0, int give_up_after = 0) {
    LoadPathResult result;
    double fraction = 0.0;
    const double initial_step = 1.0 / std::max(1, n_increments);
    double step = initial_step;
    int max_cutbacks = setup.settings.max_cutbacks;
    if (smallest > 0.0) max_cutbacks = std::max(0, static_cast<int>(std::ceil(std::log2(step / smallest) - 1e-9)));
    smallest = step / std::pow(2.0, max_cutbacks);
    // The lowest fraction whose increment failed, and how often (from
    // different starting points). Failing twice makes it likely a real
    // limit and not a step too large for Newton: the path then bisects the
    // gap towards it instead of trying it again at every halving (on
    // Griffiths & Lane at 1.5 m that saved two failing increments of 30
    // iterations each).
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
      result.increments.push_back(log);
      if (log.converged) {
        commit(point.load);
        committed_factor = point.strength_factor;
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
            << " iterations (relative residual " << log.relative_residual << ") at the smallest increment ("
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

  LoadPathResult advance(const LoadState& target, int n_increments) {
    if (setup.footing && target.settlement > 0.0 && !footing_active) {
      footing_active = true;
      footing_reference = committed_solution;
    }
    const LoadState start = committed_load;
    const double factor = committed_factor;
    return follow_path(n_increments, [&](double t) {
      return PathPoint{{start.gravity + t * (target.gravity - start.gravity),
                        start.settlement + t * (target.settlement - start.settlement)},
                       factor};
    });
  }

  LoadPathResult reduce_strength(double target_factor, int n_increments, double smallest_increment) {
    const LoadState load = committed_load;
    const double start = committed_factor;
    const double span = std::abs(target_factor - start);
    return follow_path(
        n_increments, [&](double t) { return PathPoint{load, start + t * (target_factor - start)}; },
        smallest_increment > 0.0 && span > 0.0 ? smallest_increment / span : 0.0, strength_give_up_after);
  }

  void reset(double strength_factor) {
    build_models(strength_factor);
    committed_factor = strength_factor;
    committed_solution = 0.0;
    previous_committed_solution = 0.0;
    solution = 0.0;
    footing_reference = 0.0;
    footing_active = false;
    footing_force = 0.0;
    std::fill(committed_history.begin(), committed_history.end(), PlasticHistory{});
    std::fill(trial_history.begin(), trial_history.end(), PlasticHistory{});
    std::fill(committed_stress.begin(), committed_stress.end(), StressTensor());
    std::fill(trial_stress.begin(), trial_stress.end(), StressTensor());
    std::fill(committed_zone.begin(), committed_zone.end(), ReturnZone::elastic);
    std::fill(trial_zone.begin(), trial_zone.end(), ReturnZone::elastic);
    committed_load = {};
  }

  // --- output ------------------------------------------------------------------

  // Position and value of every node of the displacement field u.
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

  double max_displacement(const dealii::Vector<double>& u) const {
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
};

ElastoplasticSolver::ElastoplasticSolver(const core::Section& section, const ElastoplasticSetup& setup)
    : impl_(std::make_unique<Impl>(section, setup)) {
  impl_->build_models(setup.strength_factor);
  impl_->setup_system();
}

ElastoplasticSolver::~ElastoplasticSolver() = default;

void ElastoplasticSolver::reset(double strength_factor) { impl_->reset(strength_factor); }

LoadPathResult ElastoplasticSolver::advance(const LoadState& target, int n_increments) {
  return impl_->advance(target, n_increments);
}

LoadPathResult ElastoplasticSolver::reduce_strength(double strength_factor, int n_increments,
                                                    double smallest_increment) {
  return impl_->reduce_strength(strength_factor, n_increments, smallest_increment);
}

double ElastoplasticSolver::strength_factor() const { return impl_->committed_factor; }

std::size_t ElastoplasticSolver::n_cells() const { return impl_->triangulation.n_active_cells(); }
std::size_t ElastoplasticSolver::n_dofs() const { return impl_->dof_handler.n_dofs(); }
const LoadState& ElastoplasticSolver::load() const { return impl_->committed_load; }

double ElastoplasticSolver::max_displacement(bool last_iterate) const {
  return impl_->max_displacement(last_iterate ? impl_->solution : impl_->committed_solution);
}

core::Point ElastoplasticSolver::displacement_at(const core::Point& point) const {
  dealii::Vector<double> value(2);
  dealii::VectorTools::point_value(impl_->dof_handler, impl_->committed_solution, Point<2>(point.x, point.y),
                                   value);
  return {value(0), value(1)};
}

double ElastoplasticSolver::footing_force() const { return impl_->footing_force; }

ElastoplasticSolver::LinearSolverStatistics ElastoplasticSolver::linear_solver_statistics() const {
  return {impl_->n_factorisations};
}

std::vector<QuadraturePointState> ElastoplasticSolver::quadrature_states(bool last_iterate) const {
  const Impl& m = *impl_;
  std::vector<QuadraturePointState> states(m.q_points.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    states[i].point = m.q_points[i];
    states[i].weight = m.q_weights[i];
    states[i].layer = m.cell_layer[i / m.n_q];
    states[i].stress = last_iterate ? m.trial_stress[i] : m.committed_stress[i];
    const PlasticHistory& history = last_iterate ? m.trial_history[i] : m.committed_history[i];
    states[i].equivalent_plastic_strain = history.equivalent_plastic_strain;
    states[i].zone = last_iterate ? m.trial_zone[i] : m.committed_zone[i];
  }
  return states;
}

std::vector<ElastoplasticSolver::NodalDisplacement> ElastoplasticSolver::nodal_displacements(
    bool failed_increment) const {
  dealii::Vector<double> u = failed_increment ? impl_->solution : impl_->committed_solution;
  if (failed_increment) u -= impl_->committed_solution;
  return impl_->nodal_values(u);
}

std::vector<ElastoplasticSolver::NodalDisplacement> ElastoplasticSolver::last_increment_displacements() const {
  dealii::Vector<double> u = impl_->committed_solution;
  u -= impl_->previous_committed_solution;
  return impl_->nodal_values(u);
}


void ElastoplasticSolver::write_vtu(const std::filesystem::path& path, bool last_iterate) const {
  const Impl& m = *impl_;
  const std::vector<QuadraturePointState> states = quadrature_states(last_iterate);
  dealii::Vector<float> plastic_strain(m.triangulation.n_active_cells()), zone(m.triangulation.n_active_cells()),
      layer(m.triangulation.n_active_cells()), mean_stress(m.triangulation.n_active_cells());
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::size_t cell = i / m.n_q;
    plastic_strain(cell) += states[i].equivalent_plastic_strain / m.n_q;
    zone(cell) = std::max(zone(cell), static_cast<float>(states[i].zone));
    layer(cell) = states[i].layer;
    mean_stress(cell) += dealii::trace(states[i].stress) / 3.0 / m.n_q;
  }
  dealii::DataOut<2> data_out;
  data_out.attach_dof_handler(m.dof_handler);
  const std::vector<std::string> names(2, "displacement");
  const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> interpretation(
      2, dealii::DataComponentInterpretation::component_is_part_of_vector);
  data_out.add_data_vector(last_iterate ? m.solution : m.committed_solution, names,
                           dealii::DataOut<2>::type_dof_data, interpretation);
  data_out.add_data_vector(plastic_strain, "equivalent_plastic_strain");
  data_out.add_data_vector(zone, "return_zone");
  data_out.add_data_vector(layer, "layer");
  data_out.add_data_vector(mean_stress, "mean_effective_stress");
  data_out.build_patches(m.setup.settings.degree);
  std::ostringstream out;
  data_out.write_vtu(out);
  core::write_file_atomically(path, out.str());
}

}  // namespace slopelab::fem
