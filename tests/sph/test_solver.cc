// The SPH solver on small particle sets: artificial viscosity only removes
// kinetic energy, particles driven into walls never cross them, the
// velocity gradient of a linear field is reproduced in the interior, results do
// not depend on the thread count, and numerical trouble names particles.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "sph/models/drucker_prager.h"
#include "sph/models/linear_elastic.h"
#include "sph/numerics/particle_generation.h"
#include "sph/numerics/solver.h"

using namespace slopelab::sph;

namespace {

template <int dim>
SolverSettings<dim> settings_for(double dx, double sound_speed) {
  SolverSettings<dim> s;
  s.dx = dx;
  s.smoothing_length = 1.2 * dx;
  s.sound_speed = sound_speed;
  s.max_speed = 1e3;
  s.gravity = 0.0;
  s.base = -100.0;
  s.domain_lower = Vector<dim>::Constant(-100.0);
  s.domain_upper = Vector<dim>::Constant(100.0);
  return s;
}

std::vector<std::unique_ptr<ConstitutiveModel>> elastic(double youngs_modulus, double nu) {
  std::vector<std::unique_ptr<ConstitutiveModel>> models;
  models.push_back(std::make_unique<LinearElastic>(youngs_modulus, nu));
  return models;
}

}  // namespace

TEST(SphSolver, ArtificialViscosityOnlyRemovesKineticEnergy) {
  // Two particles approaching head-on in a material with (almost) no
  // stiffness: the only pair force is the artificial viscosity, so the
  // kinetic energy must fall monotonically; without it, it stays.
  for (double alpha : {1.0, 0.0}) {
    Particles<2> pair;
    const double dx = 0.01;
    pair.add(Vector<2>(0.0, 0.0), 0.2, 2000.0, 0, 0);
    pair.add(Vector<2>(1.5 * dx, 0.0), 0.2, 2000.0, 0, 1);
    pair.velocity[0] = Vector<2>(1.0, 0.0);
    pair.velocity[1] = Vector<2>(-1.0, 0.0);
    auto settings = settings_for<2>(dx, 20.0);
    settings.viscosity_alpha = alpha;
    settings.stress_epsilon = 0.0;
    SphSolver<2> solver(pair, Particles<2>(), settings, elastic(1e-6, 0.3));
    double energy = solver.kinetic_energy();
    const double initial = energy;
    for (int n = 0; n < 300; ++n) {
      solver.step();
      const double now = solver.kinetic_energy();
      // The 1e-6 Pa stiffness can hand back at most its strain energy,
      // E V ε² ≈ 1e-6 Pa × 1e-4 m² × 1 = 1e-10 J, i.e. 5e-10 of the kinetic
      // energy: what stays below that is not a gain from the viscosity.
      EXPECT_LE(now, energy + 1e-9 * initial) << "step " << n;
      energy = now;
    }
    if (alpha > 0.0)
      EXPECT_LT(energy, 0.9 * initial);
    else
      EXPECT_NEAR(energy, initial, 1e-9 * initial);
    // Momentum is conserved by the pairwise-antisymmetric forces.
    const auto& p = solver.particles();
    EXPECT_NEAR((p.mass[0] * p.velocity[0] + p.mass[1] * p.velocity[1]).norm(), 0.0, 1e-12);
  }
}

// SPH sums are first-order consistent only up to the lattice's kernel
// normalisation (about 1 % at h = 1.2 dx with the cubic spline).
TEST(SphSolver, VelocityGradientOfLinearFieldIsReproducedInside) {
  const double dx = 0.01;
  auto block = box_particles<2>(Vector<2>(0, 0), Vector<2>(0.2, 0.2), dx, 2000.0, 0);
  Eigen::Matrix2d gradient;
  gradient << 0.3, -0.7, 1.1, 0.2;
  for (std::size_t i = 0; i < block.size(); ++i) block.velocity[i] = gradient * block.position[i];
  SphSolver<2> solver(block, Particles<2>(), settings_for<2>(dx, 20.0), elastic(1e6, 0.3));
  solver.compute_rates();
  int checked = 0;
  const auto& p = solver.particles();
  for (std::size_t i = 0; i < solver.n_soil(); ++i) {
    const Vector<2> x = p.position[i];
    if (x.minCoeff() < 0.05 || x.maxCoeff() > 0.15) continue;  // full kernel support
    EXPECT_LT((solver.velocity_gradient(i) - gradient).norm(), 2e-2 * gradient.norm());
    // Dρ/Dt = −ρ ∇·v.
    EXPECT_NEAR(solver.density_rate(i), -2000.0 * gradient.trace(), 2e-2 * 1000.0);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

namespace {

// A block thrown at `speed` against a roller wall at x = 0 on a fixed base
// at y = 0; returns the smallest x and y of any particle over the run.
std::pair<double, double> throw_block_at_wall(double speed, bool plastic, long& reflections) {
  const double dx = 0.01;
  auto block = box_particles<2>(Vector<2>(0.02, 0.0), Vector<2>(0.12, 0.1), dx, 2000.0, 0);
  for (auto& v : block.velocity) v = Vector<2>(-speed, -0.5 * speed);
  auto boundary = base_boundary_particles<2>(Vector<2>(-0.05, 0), Vector<2>(0.5, 0), 0.0, dx, 3, 2000.0);
  auto settings = settings_for<2>(dx, std::sqrt(5e6 / 2000.0));
  settings.gravity = 9.81;
  settings.base = 0.0;
  settings.walls = {RollerWall{0, 0.0, -1}};
  std::vector<std::unique_ptr<ConstitutiveModel>> models;
  if (plastic) {
    DruckerPragerParameters soil;
    soil.youngs_modulus = 5e6;
    soil.poisson_ratio = 0.3;
    soil.cohesion = 1e3;
    soil.friction_angle = 30.0 * M_PI / 180.0;
    models.push_back(std::make_unique<DruckerPrager>(soil));
  } else {
    models = elastic(5e6, 0.3);
  }
  SphSolver<2> solver(block, boundary, settings, std::move(models));
  double min_x = 1.0, min_y = 1.0;
  while (solver.time() < 0.1) {
    solver.step();
    for (std::size_t i = 0; i < solver.n_soil(); ++i) {
      min_x = std::min(min_x, solver.particles().position[i][0]);
      min_y = std::min(min_y, solver.particles().position[i][1]);
    }
  }
  reflections = solver.wall_reflections();
  return {min_x, min_y};
}

}  // namespace

TEST(SphSolver, ParticlesDrivenIntoWallsNeverCross) {
  // A block thrown into the corner of a roller wall and the fixed base.
  // Elastic at 2 m/s and Drucker-Prager soil at 10 m/s (a fast landslide
  // front at this scale): the ghost and boundary particles alone hold it,
  // no particle reaches the wall planes and the safety reflection is never
  // needed.
  long reflections = -1;
  auto [min_x, min_y] = throw_block_at_wall(2.0, false, reflections);
  EXPECT_GT(min_x, 0.0);
  EXPECT_GT(min_y, 0.0);
  EXPECT_EQ(reflections, 0);
  std::tie(min_x, min_y) = throw_block_at_wall(10.0, true, reflections);
  EXPECT_GT(min_x, 0.0);
  EXPECT_GT(min_y, 0.0);
  EXPECT_EQ(reflections, 0);
  // At 20 m/s (40 % of the sound speed) no particle is outside either:
  // the few that would cross within a step are reflected and counted.
  std::tie(min_x, min_y) = throw_block_at_wall(20.0, true, reflections);
  EXPECT_GE(min_x, 0.0);
  EXPECT_GE(min_y, 0.0);
}

TEST(SphSolver, DeterministicForAFixedThreadCount) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    const double dx = 0.01;
    auto block = box_particles<2>(Vector<2>(0.0, 0.0), Vector<2>(0.1, 0.1), dx, 2000.0, 0);
    auto boundary = base_boundary_particles<2>(Vector<2>(-0.05, 0), Vector<2>(0.3, 0), 0.0, dx, 3, 2000.0);
    auto settings = settings_for<2>(dx, 50.0);
    settings.gravity = 9.81;
    settings.base = 0.0;
    settings.walls = {RollerWall{0, 0.0, -1}};
    settings.min_parallel_particles = 0;  // threads even for this small block
    SphSolver<2> solver(block, boundary, settings, elastic(5e6, 0.3));
    for (int n = 0; n < 200; ++n) solver.step();
    return solver.particles();
  };
  const int default_threads = omp_get_max_threads();
  const auto one = run(1), again = run(1), two = run(2);
  omp_set_num_threads(default_threads);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one.position[i], again.position[i]);
    EXPECT_EQ(one.position[i], two.position[i]);  // gather form: order-independent
    EXPECT_EQ(one.stress[i], two.stress[i]);
  }
}

TEST(SphSolver, NumericalTroubleNamesParticlesAndTime) {
  const double dx = 0.01;
  auto block = box_particles<2>(Vector<2>(0.0, 0.0), Vector<2>(0.05, 0.05), dx, 2000.0, 0);
  block.velocity[7] = Vector<2>(500.0, 0.0);  // runaway
  auto settings = settings_for<2>(dx, 50.0);
  settings.max_speed = 100.0;
  SphSolver<2> solver(block, Particles<2>(), settings, elastic(5e6, 0.3));
  try {
    solver.step();
    FAIL() << "accepted a runaway particle";
  } catch (const NumericalFailure& failure) {
    const std::string message = failure.what();
    EXPECT_NE(message.find("particle 7 faster than the bound"), std::string::npos) << message;
    EXPECT_NE(message.find("t = "), std::string::npos) << message;
    EXPECT_NE(message.find("position ("), std::string::npos) << message;
  }
}
