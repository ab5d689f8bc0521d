// SPH throughput: particle-steps per second (soil particles ×
// time steps ÷ wall seconds) of the 2D plane-strain Drucker–Prager solver
// (c = 1 kPa, φ = 30°, ψ = 0, E = 5 MPa, cubic spline, h = 1.2 dx) on a
// square block of soil collapsing under gravity between roller walls on a
// fixed base; ~1e4 and ~1e5 particles, 1 and 2 threads. And the GEOMATE
// shaking-table slope (benchmarks/shaking-table, 3 275 particles, dx 1 cm)
// shaken by its record with the moving box: steps per second, and the
// wall time its 14 s of shaking take at that rate.
//
//   build/benchmarks/perf/bench_sph --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <string>

#include "core/case.h"
#include "core/ground_motion.h"
#include "sph/analyses/slope_model.h"

#include "sph/models/drucker_prager.h"
#include "sph/numerics/particle_generation.h"
#include "sph/numerics/solver.h"

using namespace slopelab::sph;

namespace {

SphSolver<2> collapsing_block(int n_side) {
  const double dx = 0.01, side = n_side * dx, density = 2000.0;
  auto soil = box_particles<2>(Vector<2>(0, 0), Vector<2>(side, side), dx, density, 0);
  // The floor reaches three times the block's width: the block spreads.
  auto boundary = base_boundary_particles<2>(Vector<2>(-0.03, 0), Vector<2>(3 * side + 0.03, 0),
                                             0.0, dx, 3, density);
  SolverSettings<2> settings;
  settings.dx = dx;
  settings.smoothing_length = 1.2 * dx;
  settings.sound_speed = std::sqrt(5e6 / density);
  settings.max_speed = settings.sound_speed;
  settings.cfl = 0.1;
  settings.base = 0.0;
  settings.walls = {RollerWall{0, 0.0, -1}, RollerWall{0, 3 * side, +1}};
  settings.domain_lower = Vector<2>(0.0, 0.0);
  settings.domain_upper = Vector<2>(3 * side, 4 * side);
  settings.min_parallel_particles = 0;  // threads as asked, whatever the size
  DruckerPragerParameters soil_parameters;
  soil_parameters.youngs_modulus = 5e6;
  soil_parameters.poisson_ratio = 0.3;
  soil_parameters.cohesion = 1e3;
  soil_parameters.friction_angle = 30.0 * M_PI / 180.0;
  std::vector<std::unique_ptr<ConstitutiveModel>> models;
  models.push_back(std::make_unique<DruckerPrager>(soil_parameters));
  return SphSolver<2>(std::move(soil), std::move(boundary), settings, std::move(models));
}

// args: particles per side, threads.
void DruckerPragerSteps(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  SphSolver<2> solver = collapsing_block(static_cast<int>(state.range(0)));
  for (int n = 0; n < 20; ++n) solver.step();  // past the first (sorting) steps
  long steps = 0;
  for (auto _ : state) {
    solver.step();
    ++steps;
  }
  state.counters["particles"] = static_cast<double>(solver.n_soil());
  state.counters["threads"] = static_cast<double>(state.range(1));
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(solver.n_soil()) * steps, benchmark::Counter::kIsRate);
}

// args: threads. The shaking phase's steps from the slope at rest (gravity
// switched on with the record: the cost per step is the same).
void GeomateShakingTable(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const slopelab::core::Case study_case = slopelab::core::read_case(
      std::string(SLOPELAB_SOURCE_DIR) + "/benchmarks/shaking-table/geomate-masa-slope-psi0.toml");
  SlopeModel model = build_slope_model(study_case);
  model.settings.min_parallel_particles = state.range(0) > 1 ? 0 : model.settings.min_parallel_particles;
  SphSolver<2> solver(std::move(model.soil), std::move(model.boundary), model.settings,
                      make_section_models(study_case, study_case.sph->model, 1.0));
  const slopelab::core::GroundMotion& motion = study_case.earthquake->motion;
  const slopelab::core::TableMotion table = slopelab::core::integrate_table_motion(motion.time, motion.horizontal);
  solver.attach_moving_box([&table](double t) {
    return Vector<2>(t > 0.0 ? slopelab::core::table_state_at(table, t).displacement : 0.0, 0.0);
  });
  for (int n = 0; n < 30; ++n) solver.step();
  long steps = 0;
  for (auto _ : state) {
    solver.step();
    ++steps;
  }
  state.counters["particles"] = static_cast<double>(solver.n_soil());
  state.counters["threads"] = static_cast<double>(state.range(0));
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  // Wall seconds for 14 s of shaking, (14 / dt) steps at the measured
  // rate (kIsRate | kInvert: seconds per unit counted).
  state.counters["time_for_14_s"] = benchmark::Counter(static_cast<double>(steps) / (14.0 / solver.time_step()),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(GeomateShakingTable)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

BENCHMARK(DruckerPragerSteps)
    ->Args({100, 1})
    ->Args({100, 2})
    ->Args({316, 1})
    ->Args({316, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
