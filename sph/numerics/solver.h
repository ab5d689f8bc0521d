#pragma once
// Elasto-plastic SPH for soil after Bui et al. (2008), template <int dim>.
//
// What it solves (Bui et al. 2008; see docs/sph.md):
//   continuity   Dρ_i/Dt = Σ_j m_j (v_i − v_j)·∇_i W_ij (Monaghan 1992)
//   momentum     Dv_i/Dt = Σ_j m_j (σ_i/ρ_i² + σ_j/ρ_j² + F_ij^n (R_i + R_j)
//                          − Π_ij I) ∇_i W_ij + g
//   strain rate  ε̇_i = sym(L_i), spin ω̇_i = skew(L_i),
//                L_i^{αβ} = Σ_j m_j/ρ_j (v_j^α − v_i^α) ∂W_ij/∂x_i^β
//   stress       σ̇ from the material's ConstitutiveModel (Jaumann rate).
// Boundaries: fixed boundary particles below the base with the velocity
// extrapolation of Morris, Fox & Zhu (1997), ghost particles mirrored
// across free-roller walls (Libersky et al. 1993, as Bui et al. 2008 use
// them), and optionally a rigid footing moving with a prescribed velocity
// (sph/analyses/rigid_footing.h). The base and the walls may move together
// as one rigid box with a prescribed displacement (a shaking table,
// attach_moving_box): the same boundaries, relative to the box's velocity.
// Time integration: symplectic Euler / leapfrog (kick v^{n+1} = v^n +
// dt a(σ^n), then σ^{n+1}, ρ^{n+1} from the rates of v^{n+1}, then drift
// x^{n+1} = x^n + dt v^{n+1}), dt = C h / c.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/case_schema.h"
#include "core/non_finite_state.h"
#include "core/pore_pressure_field.h"
#include "core/units.h"
#include "sph/numerics/artificial_stress_factor.h"
#include "sph/numerics/cell_list.h"
#include "sph/analyses/checkpoint.h"
#include "sph/models/constitutive_model.h"
#include "sph/numerics/particles.h"
#include "sph/analyses/rigid_footing.h"

namespace slopelab::sph {

enum class KernelKind { cubic_spline, wendland_c2 };
KernelKind kernel_from_name(const std::string& name);  // "cubic-spline" | "wendland-c2"

// A free-roller wall: the plane x[axis] = position; soil lies on the side
// opposite `outward` (−1: the wall bounds the soil from below on that axis).
struct RollerWall {
  int axis = 0;
  double position = 0.0;
  int outward = -1;
};

// Periodic sides on the first axis: the section's ends x = lower and
// x = upper are joined, a particle leaving one enters the other and the
// particles within the kernel support of one end see those of the other as
// ghost copies shifted by the period (no mirror: velocity and stress as
// they are). An infinitely long layer or slope in a box as short as its
// period (the site-response layer; no side walls carry the soil).
struct PeriodicSides {
  bool enabled = false;
  double lower = 0.0, upper = 0.0;  // m
  double period() const { return upper - lower; }
};

// The displacement of a moving box (the base, its boundary particles and
// the roller walls as one rigid body: a shaking table) at time t of the run,
// from where they were built; zero for t <= 0 (at rest before).
template <int dim>
using BoxDisplacement = std::function<Vector<dim>(double time)>;

template <int dim>
struct SolverSettings {
  double dx = 0.0;                // m, initial spacing (artificial stress d_o)
  double smoothing_length = 0.0;  // m, h
  KernelKind kernel = KernelKind::cubic_spline;
  // Defaults: those of [sph] (core/case_sph.cc).
  double cfl = core::declared_number("sph.cfl");
  double sound_speed = 0.0;       // m/s, c
  double max_speed = 0.0;         // m/s; faster is a numerical failure
  double viscosity_alpha = core::declared_number("sph.artificial_viscosity.alpha");  // α_Π
  double viscosity_beta = core::declared_number("sph.artificial_viscosity.beta");    // β_Π
  double stress_epsilon = core::declared_number("sph.artificial_stress.epsilon");  // ε
  double stress_exponent = core::declared_number("sph.artificial_stress.n");       // n
  double gravity = core::declared_number("sph.gravity");  // m/s2, along −e_{dim−1}
  // Gravity turned by this angle (rad) from −e_{dim−1} towards +e_0: the
  // frame of a base inclined at that angle, falling towards +x (tests of
  // the friction on an incline; 0 for every analysis of a section).
  double gravity_tilt = 0.0;
  double base = 0.0;              // m, elevation of the fixed base
  std::vector<RollerWall> walls;
  PeriodicSides periodic;  // on axis 0; not with walls on that axis
  // Pore water (Bui et al. 2009's effective-stress SPH): u at every soil
  // and boundary particle from this field, evaluated at the particle's
  // position and at time() every step (the particles move and the field may
  // change in time; a field on another clock is a core::TimeMappedPorePressure).
  // The particles' stress is then the effective stress; none: dry.
  std::shared_ptr<const core::PorePressureField> pore_pressure;
  // Evaluate the field at each particle's initial position instead: the
  // particle carries its pore water as it moves (a study's runout after
  // failure, coupling::runout_pore_pressure in coupling/rainfall_study.h).
  bool pore_pressure_at_initial_position = false;
  // Below this many soil particles the loops run on one thread: a step of a
  // few thousand particles takes well under a millisecond, less than the
  // cost of waking and joining the threads six times per step (far less on
  // a machine whose cores are shared).
  std::size_t min_parallel_particles = 4000;
  // The domain: a soil particle outside it stops the run.
  Vector<dim> domain_lower = Vector<dim>::Zero();
  Vector<dim> domain_upper = Vector<dim>::Zero();
  // Tests only: a soil particle's stress becomes NaN at this step.
  core::NanInjection nan_injection;
};

// The soil running away faster than the run can follow (a speed above the
// bound, a particle leaving the domain): the message names the particles
// (id, position, velocity) and the time. A NaN or an infinity in the state
// is core::NonFiniteState instead, with the same message: a fault, never a
// failed trial.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <int dim>
class SphSolver {
 public:
  // `soil` are the particles to integrate; `boundary` the fixed boundary
  // particles below the base (their mass / density give their volume);
  // `models[m]` the constitutive model of material m.
  SphSolver(Particles<dim> soil, Particles<dim> boundary, SolverSettings<dim> settings,
            std::vector<std::unique_ptr<ConstitutiveModel>> models);

  // Replaces the constitutive models (gravity loading → runout).
  void set_models(std::vector<std::unique_ptr<ConstitutiveModel>> models);
  // Replaces the pore-pressure field (see SolverSettings::pore_pressure).
  void set_pore_pressure(std::shared_ptr<const core::PorePressureField> field) {
    settings_.pore_pressure = std::move(field);
  }
  void set_pore_pressure_at_initial_position(bool carried) {
    settings_.pore_pressure_at_initial_position = carried;
  }
  // Local damping coefficient (Cundall's local non-viscous damping, as the
  // SPH shallow-foundation analyses use it; 0 = none): each acceleration
  // component is reduced by damping |a| against the velocity.
  void set_local_damping(double damping) { local_damping_ = damping; }
  // Velocities to zero, displacements measured from here, time to zero.
  void restart_from_current_state();

  // The rigid footing (one at most): its particles follow the boundary
  // particles in particles(), [n_soil + n_boundary, ghost_begin()). Throws
  // std::logic_error when one is attached already.
  void attach_footing(RigidFooting<dim> footing);
  const RigidFooting<dim>* footing() const { return footing_ ? &*footing_ : nullptr; }
  void set_footing_velocity(const Vector<dim>& velocity);
  // The soil's force on the footing at the last step (from the stresses at
  // its start): N per metre in 2D, N in 3D; zero without a footing.
  const Vector<dim>& footing_force() const { return footing_force_; }
  // Soil particles found inside the footing after a drift and put back out
  // (each one counted; the footing's boundary forces should keep it zero).
  long footing_reflections() const { return footing_reflections_; }
  std::size_t n_footing() const { return n_footing_; }
  std::size_t ghost_begin() const { return n_soil_ + n_boundary_ + n_footing_; }

  // The base, its boundary particles and the roller walls move from now on
  // as one rigid box with this displacement (SphSolver::time() is its
  // clock). Its velocity over each step is the displacement's difference
  // quotient, so that the box is where `displacement` says at every step
  // (no drift); its acceleration is the second difference. Throws
  // std::logic_error with a footing (they are not combined) or a second box.
  void attach_moving_box(BoxDisplacement<dim> displacement);
  bool has_moving_box() const { return static_cast<bool>(box_motion_); }
  // The box at time(): displacement from where it was built, and its
  // velocity over the last step (zero without a box).
  const Vector<dim>& box_displacement() const { return box_displacement_; }
  const Vector<dim>& box_velocity() const { return box_velocity_; }

  void step();
  // The whole state that the next steps depend on (soil and boundary
  // particles in their storage order, time, step count, reflections,
  // damping, walls): a solver built from the same case that reads it
  // continues bit for bit as the one that wrote it (for a fixed thread
  // count). The constitutive models are not included (set_models).
  void write_state(CheckpointWriter& writer) const;
  // Throws CheckpointError when the checkpoint does not fit this solver
  // (dimension, particle counts).
  void read_state(CheckpointReader& reader);
  double time() const { return time_; }
  double time_step() const { return time_step_; }
  long steps() const { return steps_; }
  std::size_t n_soil() const { return n_soil_; }
  std::size_t n_boundary() const { return n_boundary_; }
  // Soil particles are the first n_soil() entries (their order changes when
  // they are re-sorted by cell; `id` is stable).
  const Particles<dim>& particles() const { return particles_; }
  Particles<dim>& particles() { return particles_; }
  const SolverSettings<dim>& settings() const { return settings_; }

  // Both relative to the moving box when there is one (the soil's motion
  // in the box; its rigid motion with the box is no deformation).
  double kinetic_energy() const;    // J (per metre in 2D)
  double max_displacement() const;  // m
  // Soil particles pushed back across a wall or the base by the position
  // check after the drift (each one an elastic reflection; reported).
  long wall_reflections() const { return wall_reflections_; }
  // The last computed rates of soil particle i (tests).
  const Eigen::Matrix<double, dim, dim>& velocity_gradient(std::size_t i) const {
    return velocity_gradient_[i];
  }
  const Vector<dim>& acceleration(std::size_t i) const { return acceleration_[i]; }
  double density_rate(std::size_t i) const { return density_rate_[i]; }
  // Rates of the current state without advancing (tests).
  void compute_rates();

 private:
  using Matrix = Eigen::Matrix<double, dim, dim>;
  void build_ghosts();
  void build_periodic_ghosts();
  // The axis a ghost is mirrored on (0 for a periodic copy).
  int ghost_axis(std::size_t ghost) const {
    const int wall = ghost_wall_[ghost];
    return wall < 0 ? 0 : settings_.walls[static_cast<std::size_t>(wall)].axis;
  }
  void update_pore_pressures();
  void compute_artificial_stress();
  void prepare_neighbours();
  template <class Function>
  void with_kernel(Function&& function) const;
  template <class Kernel>
  void compute_accelerations_with(const Kernel& kernel);
  // Pass 1, split by the kind of neighbour j (particles.h): what a soil
  // particle i brings to its pairs, what neighbour j contributes as its
  // kind defines it, and the pair's acceleration from the two.
  enum class NeighbourKind { soil_or_ghost, boundary, footing };
  NeighbourKind neighbour_kind(std::size_t j) const;
  struct PairConstants;  // solver.cc
  struct SoilSide;
  struct Partner;
  PairConstants pair_constants() const;
  void prepare_acceleration_pass();
  template <class Kernel>
  void accelerate_soil_particle(std::size_t i, const Kernel& kernel, const PairConstants& constants);
  Partner soil_or_ghost_partner(std::size_t j, const SoilSide& i) const;
  Partner footing_partner(const Vector<dim>& x_j, const SoilSide& i, const PairConstants& constants) const;
  Partner boundary_partner(std::size_t j, const Vector<dim>& x_j, const SoilSide& i,
                           const PairConstants& constants) const;
  Vector<dim> pair_acceleration(const SoilSide& i, std::size_t j, const Partner& partner, const Vector<dim>& x_ij,
                                double r_squared, double r, const Vector<dim>& grad_w,
                                const PairConstants& constants) const;
  double footing_beta(const Vector<dim>& x_j, const FootingContact<dim>& contact) const;
  // Pass 2, split as pass 1: what neighbour j of each kind contributes to
  // soil particle i's density rate and velocity gradient.
  template <class Kernel>
  void compute_deformation_rates_with(const Kernel& kernel);
  struct NeighbourMotion;
  NeighbourMotion neighbour_motion(std::size_t j, const Vector<dim>& x_j, const SoilSide& i) const;
  template <class Kernel>
  void deform_soil_particle(std::size_t i, const Kernel& kernel, double support_squared);
  void kick();
  void update_stress_and_drift();
  // The box, its walls and base at d(time); its velocity over the step
  // ending at `time` and its acceleration there.
  void place_box(double time);
  // The normal velocity of a mirror image across a wall (or the base) whose
  // normal is `axis`: reversed relative to the box, 2 v_box − v (−v at rest).
  double mirrored_normal_velocity(double normal_velocity, int axis) const {
    return box_motion_ ? 2.0 * box_velocity_[axis] - normal_velocity : -normal_velocity;
  }
  double wall_distance(const Vector<dim>& x) const;
  double boundary_beta(const Vector<dim>& boundary_position, double soil_wall_distance) const;
  void check_state() const;
  void sort_soil_by_cell();

  Particles<dim> particles_;  // soil | boundary | ghosts
  std::size_t n_soil_ = 0;
  std::size_t n_boundary_ = 0;
  std::size_t n_footing_ = 0;
  std::optional<RigidFooting<dim>> footing_;
  std::vector<Vector<dim>> footing_pair_force_;  // per soil particle, this step
  Vector<dim> footing_force_ = Vector<dim>::Zero();
  long footing_reflections_ = 0;
  std::vector<int> ghost_wall_;           // wall of each ghost (index − n_soil − n_boundary); −1: periodic copy
  std::vector<std::size_t> ghost_source_;  // the particle it mirrors (soil or an earlier ghost)
  SolverSettings<dim> settings_;
  std::vector<std::unique_ptr<ConstitutiveModel>> models_;
  CellList<dim> cells_;
  double boundary_volume_ = 0.0;
  double local_damping_ = 0.0;
  bool parallel_ = false;  // OpenMP loops (large particle counts only)
  double time_ = 0.0;
  double time_step_ = 0.0;
  long steps_ = 0;
  long wall_reflections_ = 0;
  // The moving box (none: box_motion_ empty): the walls' and the base's
  // positions when it was attached, its state at the current time.
  BoxDisplacement<dim> box_motion_;
  std::vector<double> box_wall_origin_;
  double box_base_origin_ = 0.0;
  double box_periodic_origin_ = 0.0;  // periodic.lower when the box was attached
  Vector<dim> box_displacement_ = Vector<dim>::Zero();
  Vector<dim> box_velocity_ = Vector<dim>::Zero();
  Vector<dim> box_acceleration_ = Vector<dim>::Zero();
  Vector<dim> box_displacement_at_start_ = Vector<dim>::Zero();  // where displacements count from

  std::vector<double> density_rate_;
  std::vector<Matrix> velocity_gradient_;
  std::vector<Vector<dim>> acceleration_;
  std::vector<Matrix> artificial_stress_;  // R (Gray, Monaghan & Swift 2001), soil and ghosts
  std::vector<char> has_artificial_stress_;  // R ≠ 0 (skips F^n for most pairs)
  // σ/ρ² of every soil and ghost particle at t_n (the momentum sum reads it
  // once per pair; computed once per particle per step).
  std::vector<Matrix> stress_over_density_squared_;
  ArtificialStressFactor stress_factor_;  // F^n (Monaghan 2000), built on first use
  // The neighbours pass 1 found for each soil particle, which pass 2 reuses
  // (the positions do not change between them; the scan of the 3^dim cells
  // and the kernel were a third of a step): up to neighbour_capacity_ per
  // particle, j and dW/dr / r; a particle with more scans its cells again.
  std::size_t neighbour_capacity_ = 0;
  std::vector<std::uint32_t> neighbour_index_;
  std::vector<double> neighbour_gradient_factor_;
  std::vector<std::uint32_t> neighbour_count_;
};

}  // namespace slopelab::sph
