// The moving box of a shaking table (SphSolver::attach_moving_box): the
// base, its boundary particles and the walls follow the prescribed
// displacement exactly; a box at rest changes nothing; a box moving at a
// constant velocity carries soil moving with it as if both were at rest
// (Galilean invariance of the boundary treatment); and a wide elastic layer
// on a slowly shaken base deforms as the closed-form shear beam says.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "sph/models/linear_elastic.h"
#include "sph/numerics/particle_generation.h"
#include "sph/numerics/solver.h"

using namespace slopelab::sph;

namespace {

constexpr double density = 2000.0, youngs_modulus = 20e6, poisson_ratio = 0.3;

struct Layer {
  double width = 0.0, height = 0.0, dx = 0.0;
  bool walls = false;
  double gravity = 0.0;
  bool periodic = false;
};

SphSolver<2> layer_solver(const Layer& layer) {
  const double dx = layer.dx, h = 1.2 * dx;
  auto soil = box_particles<2>(Vector<2>::Zero(), Vector<2>(layer.width, layer.height), dx, density, 0);
  const int layers = static_cast<int>(std::ceil(2.0 * h / dx));
  // The boundary reaches past the soil by the support and the table's travel.
  const double margin = layers * dx + 0.2;
  auto boundary = base_boundary_particles<2>(Vector<2>(-margin, -margin), Vector<2>(layer.width + margin, 1.0), 0.0,
                                             dx, layers, density);
  SolverSettings<2> settings;
  settings.dx = dx;
  settings.smoothing_length = h;
  settings.sound_speed = std::sqrt(youngs_modulus / density);
  settings.max_speed = settings.sound_speed;
  settings.cfl = 0.2;
  settings.gravity = layer.gravity;
  settings.stress_epsilon = 0.0;
  settings.base = 0.0;
  if (layer.walls) settings.walls = {RollerWall{0, 0.0, -1}, RollerWall{0, layer.width, +1}};
  if (layer.periodic) settings.periodic = PeriodicSides{true, 0.0, layer.width};
  settings.domain_lower = Vector<2>::Constant(-5.0);
  settings.domain_upper = Vector<2>::Constant(5.0 + layer.width);
  std::vector<std::unique_ptr<ConstitutiveModel>> models;
  models.push_back(std::make_unique<LinearElastic>(youngs_modulus, poisson_ratio));
  return SphSolver<2>(std::move(soil), std::move(boundary), settings, std::move(models));
}

// Soil particles by id (their storage order changes).
std::vector<std::size_t> by_id(const SphSolver<2>& solver) {
  std::vector<std::size_t> index(solver.n_soil());
  for (std::size_t i = 0; i < solver.n_soil(); ++i)
    index[static_cast<std::size_t>(solver.particles().id[i])] = i;
  return index;
}

}  // namespace

TEST(MovingBox, BoundaryWallsAndBaseAreWhereTheDisplacementSays) {
  SphSolver<2> solver = layer_solver({0.4, 0.2, 0.02, true, 9.81});
  const double amplitude = 0.01, omega = 2.0 * M_PI * 3.0;
  const std::vector<Vector<2>> built(solver.particles().initial_position.begin() + solver.n_soil(),
                                     solver.particles().initial_position.begin() + solver.n_soil() +
                                         solver.n_boundary());
  solver.attach_moving_box([&](double t) {
    return Vector<2>(t > 0.0 ? amplitude * std::sin(omega * t) : 0.0, t > 0.0 ? 0.1 * amplitude * std::sin(omega * t) : 0.0);
  });
  for (int k = 0; k < 300; ++k) solver.step();
  const double t = solver.time();
  const Vector<2> expected(amplitude * std::sin(omega * t), 0.1 * amplitude * std::sin(omega * t));
  EXPECT_EQ(solver.box_displacement(), expected);
  for (std::size_t b = 0; b < solver.n_boundary(); ++b)
    EXPECT_EQ(solver.particles().position[solver.n_soil() + b], built[b] + expected);
  EXPECT_EQ(solver.settings().walls[0].position, expected[0]);
  EXPECT_EQ(solver.settings().walls[1].position, 0.4 + expected[0]);
  EXPECT_EQ(solver.settings().base, expected[1]);
  // Its velocity is that of the last step, as the soil's.
  const double dt = solver.time_step();
  EXPECT_NEAR(solver.box_velocity()[0], amplitude * (std::sin(omega * t) - std::sin(omega * (t - dt))) / dt, 1e-12);
  EXPECT_THROW(solver.attach_moving_box([](double) { return Vector<2>::Zero(); }), std::logic_error);
}

// A box whose displacement stays zero is no box: the same state bit for bit.
TEST(MovingBox, BoxAtRestChangesNothing) {
  const Layer layer{0.4, 0.2, 0.02, true, 9.81};
  SphSolver<2> fixed = layer_solver(layer);
  SphSolver<2> boxed = layer_solver(layer);
  boxed.attach_moving_box([](double) { return Vector<2>::Zero(); });
  for (int k = 0; k < 200; ++k) {
    fixed.step();
    boxed.step();
  }
  for (std::size_t i = 0; i < fixed.n_soil(); ++i) {
    EXPECT_EQ(fixed.particles().position[i], boxed.particles().position[i]);
    EXPECT_EQ(fixed.particles().velocity[i], boxed.particles().velocity[i]);
    EXPECT_EQ(fixed.particles().stress[i], boxed.particles().stress[i]);
  }
  EXPECT_EQ(fixed.kinetic_energy(), boxed.kinetic_energy());
}

// Galilean invariance: soil and box moving together at V (soil velocities V,
// box d = V t) evolve, relative to the box, as both at rest do: the walls'
// ghosts, the base's extrapolation and the reflections all see the
// velocity relative to the box. Gravity loads the soil meanwhile.
TEST(MovingBox, UniformMotionOfSoilAndBoxIsNoDeformation) {
  const Layer layer{0.4, 0.2, 0.02, true, 9.81};
  const Vector<2> speed(0.3, 0.0);
  SphSolver<2> resting = layer_solver(layer);
  SphSolver<2> moving = layer_solver(layer);
  for (std::size_t i = 0; i < moving.n_soil(); ++i) moving.particles().velocity[i] = speed;
  moving.attach_moving_box([&](double t) { return Vector<2>(speed * t); });
  for (int k = 0; k < 400; ++k) {
    resting.step();
    moving.step();
  }
  const auto resting_index = by_id(resting), moving_index = by_id(moving);
  double largest_position_difference = 0.0, largest_stress = 0.0, largest_stress_difference = 0.0;
  for (std::size_t id = 0; id < resting.n_soil(); ++id) {
    const std::size_t r = resting_index[id], m = moving_index[id];
    const Vector<2> relative = moving.particles().position[m] - moving.box_displacement();
    largest_position_difference =
        std::max(largest_position_difference, (relative - resting.particles().position[r]).norm());
    largest_stress = std::max(largest_stress, resting.particles().stress[r].norm());
    largest_stress_difference = std::max(
        largest_stress_difference, (moving.particles().stress[m] - resting.particles().stress[r]).norm());
  }
  EXPECT_GT(resting.max_displacement(), 1e-5);  // gravity has moved the soil
  EXPECT_LT(largest_position_difference, 1e-9);
  EXPECT_LT(largest_stress_difference, 1e-6 * largest_stress);
  EXPECT_NEAR(moving.kinetic_energy(), resting.kinetic_energy(), 1e-6 * resting.kinetic_energy());
}

// A layer of height H, ten times as wide (no walls: its middle is the
// one-dimensional shear beam), shaken at its base by a = A sin ωt well below
// its first natural frequency. The steady motion of the shear beam relative
// to its base is u(y, t) = −(A/ω²)(cos(k (H − y)) / cos(kH) − 1) sin ωt,
// k = ω / V_s, V_s = √(G/ρ) (a standard result of soil dynamics, e.g.
// Kramer 1996 §7.2): at the surface the amplitude (A/ω²)(1/cos kH − 1) ≈
// A H² / (2 V_s²), the static shear strain of the layer's inertia. The
// simulation ramps the motion up over two periods; the amplitude fitted to
// the last periods is compared with the closed form. SPH is softer by a
// discretisation error that falls with dx (H/dx = 10: +6.9 %, H/dx = 20:
// +4.6 %): the base's velocity extrapolation with β capped at 1.5 puts the
// zero velocity dx/6 below the base (H² is then 3.4 % larger at H/dx = 10),
// and the kernel is truncated at the free surface. Hence 8 % at H/dx = 10.
namespace {

struct ShearBeamFit {
  double in_phase = 0.0, out_of_phase = 0.0, closed_form = 0.0;  // m
};

ShearBeamFit shake_layer(const Layer& layer) {
  SphSolver<2> solver = layer_solver(layer);
  const double frequency = 10.0, omega = 2.0 * M_PI * frequency, amplitude = 3.0, ramp = 2.0 / frequency;
  // Displacement of a = A sin ωt · min(1, t / ramp) from rest, integrated
  // numerically once (fine samples) and interpolated.
  const double sample = 1e-6, end_time = 6.0 / frequency;
  std::vector<double> displacement(static_cast<std::size_t>(end_time / sample) + 3, 0.0);
  double velocity = 0.0;
  for (std::size_t k = 1; k < displacement.size(); ++k) {
    const double t = (k - 0.5) * sample;
    velocity += sample * amplitude * std::sin(omega * t) * std::min(1.0, t / ramp);
    displacement[k] = displacement[k - 1] + sample * velocity;
  }
  solver.attach_moving_box([&](double t) {
    if (t <= 0.0) return Vector<2>::Zero().eval();
    const double position = t / sample;
    const std::size_t k = std::min(static_cast<std::size_t>(position), displacement.size() - 2);
    const double fraction = position - k;
    return Vector<2>((1.0 - fraction) * displacement[k] + fraction * displacement[k + 1], 0.0);
  });
  // The surface row of the middle column band (|x − W/2| < H/2).
  std::vector<std::size_t> surface;
  for (std::size_t i = 0; i < solver.n_soil(); ++i) {
    const Vector<2>& x = solver.particles().position[i];
    if (std::abs(x[0] - 0.5 * layer.width) < 0.5 * layer.height && x[1] > layer.height - layer.dx) surface.push_back(i);
  }
  if (surface.empty()) {
    ADD_FAILURE() << "no surface particles";
    return {};
  }
  std::vector<std::int64_t> surface_ids;
  for (std::size_t i : surface) surface_ids.push_back(solver.particles().id[i]);
  // Least squares of u_rel(t) = s sin ωt + c cos ωt over the last two periods.
  double ss = 0.0, sc = 0.0, cc = 0.0, us = 0.0, uc = 0.0;
  while (solver.time() < end_time) {
    solver.step();
    if (solver.time() < end_time - 2.0 / frequency) continue;
    const auto index = by_id(solver);
    double relative = 0.0;
    for (std::int64_t id : surface_ids) {
      const std::size_t i = index[static_cast<std::size_t>(id)];
      relative += solver.particles().position[i][0] - solver.particles().initial_position[i][0];
    }
    relative = relative / surface_ids.size() - solver.box_displacement()[0];
    const double s = std::sin(omega * solver.time()), c = std::cos(omega * solver.time());
    ss += s * s;
    sc += s * c;
    cc += c * c;
    us += relative * s;
    uc += relative * c;
  }
  const double determinant = ss * cc - sc * sc;
  const double sine_part = (us * cc - uc * sc) / determinant, cosine_part = (uc * ss - us * sc) / determinant;
  const double shear_modulus = youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  const double wave_number = omega / std::sqrt(shear_modulus / density);
  const double expected = -(amplitude / (omega * omega)) * (1.0 / std::cos(wave_number * layer.height) - 1.0);
  std::cout << "shear beam: surface amplitude " << sine_part << " m (closed form " << expected << "), out of phase "
            << cosine_part << " m\n";
  return {sine_part, cosine_part, expected};
}

}  // namespace

TEST(MovingBox, ShakenLayerDeformsAsTheShearBeam) {
  const ShearBeamFit fit = shake_layer({2.0, 0.2, 0.02, false, 0.0});
  EXPECT_NEAR(fit.in_phase, fit.closed_form, 0.08 * std::abs(fit.closed_form));
  EXPECT_LT(std::abs(fit.out_of_phase), 0.1 * std::abs(fit.closed_form));
}

// The same layer one tenth as wide with periodic sides: the infinite layer
// itself, as close to the closed form as the wide one's middle.
TEST(MovingBox, PeriodicLayerIsTheInfiniteShearBeam) {
  const ShearBeamFit fit = shake_layer({0.2, 0.2, 0.02, false, 0.0, true});
  EXPECT_NEAR(fit.in_phase, fit.closed_form, 0.08 * std::abs(fit.closed_form));
  EXPECT_LT(std::abs(fit.out_of_phase), 0.1 * std::abs(fit.closed_form));
}

// A periodic layer drifting at a uniform speed through its ends (no base,
// no gravity): every particle re-enters at the other end, stays inside,
// keeps its neighbours (no stress arises) and its displacement is v t.
TEST(MovingBox, PeriodicEndsLetTheSoilThroughUnchanged) {
  const double dx = 0.02, width = 0.2, height = 0.1;
  auto soil = box_particles<2>(Vector<2>::Zero(), Vector<2>(width, height), dx, density, 0);
  SolverSettings<2> settings;
  settings.dx = dx;
  settings.smoothing_length = 1.2 * dx;
  settings.sound_speed = std::sqrt(youngs_modulus / density);
  settings.max_speed = settings.sound_speed;
  settings.gravity = 0.0;
  settings.base = -1.0;
  settings.periodic = PeriodicSides{true, 0.0, width};
  settings.domain_lower = Vector<2>::Constant(-1.0);
  settings.domain_upper = Vector<2>::Constant(1.0);
  std::vector<std::unique_ptr<ConstitutiveModel>> models;
  models.push_back(std::make_unique<LinearElastic>(youngs_modulus, poisson_ratio));
  SphSolver<2> solver(std::move(soil), Particles<2>{}, settings, std::move(models));
  const double speed = 2.0;
  for (std::size_t i = 0; i < solver.n_soil(); ++i) solver.particles().velocity[i] = Vector<2>(speed, 0.0);
  double largest_stress = 0.0;
  while (solver.time() < 1.5 * width / speed) solver.step();
  const auto& p = solver.particles();
  for (std::size_t i = 0; i < solver.n_soil(); ++i) {
    EXPECT_GE(p.position[i][0], 0.0);
    EXPECT_LT(p.position[i][0], width);
    EXPECT_NEAR((p.position[i] - p.initial_position[i])[0], speed * solver.time(), 1e-6);
    largest_stress = std::max(largest_stress, p.stress[i].norm());
  }
  // The free top and bottom rows relax a little (the lattice is not in
  // equilibrium at a free surface), nothing more: no shock at the seam.
  EXPECT_LT(largest_stress, 1e3);
}
