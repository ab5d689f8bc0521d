// The runout analysis from a case: set-up (particles, boundary, walls,
// models), the initial state, the run until at rest, the reduced results.
#include "sph/analyses/runout.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/time_mapped_pore_pressure.h"
#include "core/required_tables.h"
#include "sph/analyses/checkpoint.h"
#include "sph/models/constitutive_model.h"
#include "sph/analyses/initial_state.h"
#include "sph/analyses/phase_loop.h"
#include "sph/analyses/slope_model.h"
#include "sph/output/snapshot_writer.h"
#include "sph/numerics/solver.h"
#include "sph/analyses/wall_clock.h"

namespace slopelab::sph {

namespace {

// x of the slope's toe (see runout.h).
double initial_toe(const core::Section& section, int toe_direction) {
  const auto& vertices = section.surface().vertices();
  const double tolerance = 1e-6 * (1.0 + std::abs(section.base()));
  if (toe_direction > 0) {
    const double end_elevation = vertices.back().y;
    std::size_t k = vertices.size() - 1;
    while (k > 0 && std::abs(vertices[k - 1].y - end_elevation) <= tolerance) --k;
    return vertices[k].x;
  }
  const double end_elevation = vertices.front().y;
  std::size_t k = 0;
  while (k + 1 < vertices.size() && std::abs(vertices[k + 1].y - end_elevation) <= tolerance) ++k;
  return vertices[k].x;
}

// The front: farthest moved particle on the original ground, toe side.
double front_position(const SphSolver<2>& solver, const core::Section& section, double toe,
                      int toe_direction) {
  const auto& p = solver.particles();
  const double dx = solver.settings().dx;
  double front = toe;
  for (std::size_t i = 0; i < solver.n_soil(); ++i) {
    const Vector<2>& x = p.position[i];
    if ((x[0] - front) * toe_direction <= 0.0) continue;
    if ((x - p.initial_position[i]).norm() <= 0.5 * dx) continue;
    const double ground = section.surface_elevation(std::clamp(x[0], section.x_min(), section.x_max()));
    if (x[1] > ground - 0.25 * dx) front = x[0];
  }
  return front;
}

double highest_soil(const SphSolver<2>& solver) {
  double top = std::numeric_limits<double>::lowest();
  for (std::size_t i = 0; i < solver.n_soil(); ++i) top = std::max(top, solver.particles().position[i][1]);
  return top + 0.5 * solver.settings().dx - solver.settings().base;
}

// The set-up's sizes and steps in the result.
void describe_set_up(RunoutResult& result, const SphSolver<2>& solver, const core::SphSettings& config) {
  result.n_particles = solver.n_soil();
  result.n_boundary_particles = solver.n_boundary();
  result.dx = config.dx;
  result.smoothing_length = solver.settings().smoothing_length;
  result.time_step = solver.time_step();
  result.sound_speed = solver.settings().sound_speed;
}

// The runout proper: from rest with the runout's models and water, a step
// at a time until at rest or end_time, with the history (and snapshots)
// every output_interval and a checkpoint every checkpoint_interval
// (PhaseLoop). The energy peak goes into the checkpoint with the history,
// so that a resumed run finds the same rest at the same step.
class RunoutPhase {
 public:
  RunoutPhase(const core::Case& study_case, const RunoutOptions& options, SphSolver<2>& solver,
              RunoutResult& result)
      : section_(study_case.section),
        config_(*study_case.sph),
        options_(options),
        solver_(solver),
        result_(result),
        loop_(solver, loop_settings(config_, options), study_case.input_json,
              {[this] { return at_rest_after_step(); }, [this] { record(); },
               [this](CheckpointWriter& writer) { write_bookkeeping(writer); },
               [this](CheckpointReader& reader) { read_bookkeeping(reader); }}) {}

  // A resumed run restores everything from the checkpoint (including the
  // initial state's result), so the loading is skipped.
  bool resuming() const { return loop_.resuming(); }
  void begin(std::vector<std::unique_ptr<ConstitutiveModel>> runout_models);
  void run_until_at_rest();
  const PhaseLoop& loop() const { return loop_; }

 private:
  static PhaseLoopSettings loop_settings(const core::SphSettings& config, const RunoutOptions& options) {
    return {config.output_interval, config.checkpoint_interval, options.checkpoint_file,
            {sph_checkpoint_format, "sph-runout", "an SPH runout", "[sph]"}, options.stop_after_checkpoints,
            options.resume, options.snapshot_folder};
  }
  void record();
  void write_bookkeeping(CheckpointWriter& writer) const;
  void read_bookkeeping(CheckpointReader& reader);
  // The kinetic energy past its peak below the tolerance.
  bool at_rest_after_step();

  const core::Section& section_;
  const core::SphSettings& config_;
  const RunoutOptions& options_;
  SphSolver<2>& solver_;
  RunoutResult& result_;
  bool past_peak_ = false;
  PhaseLoop loop_;
};

void RunoutPhase::begin(std::vector<std::unique_ptr<ConstitutiveModel>> runout_models) {
  // The runout with the (reduced) strength, from rest, under the water of
  // the runout's time.
  solver_.set_models(std::move(runout_models));
  if (options_.pore_pressure) solver_.set_pore_pressure(options_.pore_pressure);
  solver_.set_pore_pressure_at_initial_position(options_.pore_pressure_carried);
  result_.toe_direction = section_.faces_left() ? -1 : +1;
  result_.initial_toe = initial_toe(section_, result_.toe_direction);
  if (loop_.resuming()) {
    loop_.read_checkpoint();
    result_.resumed_from = solver_.time();
  } else {
    solver_.restart_from_current_state();
    result_.initial_height = highest_soil(solver_);
    loop_.record();
  }
}

void RunoutPhase::run_until_at_rest() {
  result_.at_rest = loop_.run("runout", config_.end_time, options_.progress);
  if (result_.history.back().time < solver_.time()) loop_.record();
  result_.checkpoints_written = loop_.checkpoints_written();
}

bool RunoutPhase::at_rest_after_step() {
  const double energy = solver_.kinetic_energy();
  if (energy > result_.peak_kinetic_energy) result_.peak_kinetic_energy = energy;
  else if (energy < 0.5 * result_.peak_kinetic_energy) past_peak_ = true;
  return past_peak_ && energy < config_.kinetic_energy_tolerance * result_.peak_kinetic_energy;
}

void RunoutPhase::record() {
  result_.history.push_back({solver_.time(), solver_.kinetic_energy(), solver_.max_displacement(),
                             front_position(solver_, section_, result_.initial_toe, result_.toe_direction)});
}

void RunoutPhase::write_bookkeeping(CheckpointWriter& writer) const {
  writer.put(result_.loading);
  writer.put(result_.initial_height);
  writer.put(result_.peak_kinetic_energy);
  writer.put<std::uint8_t>(past_peak_);
  writer.put_vector(result_.history);
}

void RunoutPhase::read_bookkeeping(CheckpointReader& reader) {
  result_.loading = reader.get<GravityLoadingResult>();
  result_.initial_height = reader.get<double>();
  result_.peak_kinetic_energy = reader.get<double>();
  past_peak_ = reader.get<std::uint8_t>() != 0;
  result_.history = reader.get_vector<RunoutHistoryRow>();
}

// The runout distance, the travel time and the heights from the history
// and the final state.
void reduce_runout(RunoutResult& result, const SphSolver<2>& solver) {
  result.steps = solver.steps();
  result.simulated_time = solver.time();
  result.final_toe = result.history.back().toe_position;
  result.runout_distance = std::abs(result.final_toe - result.initial_toe);
  result.max_displacement = solver.max_displacement();
  result.final_height = highest_soil(solver);
  result.wall_reflections = solver.wall_reflections();
  result.travel_time = 0.0;
  for (const RunoutHistoryRow& row : result.history)
    if (std::abs(row.toe_position - result.initial_toe) >= 0.99 * result.runout_distance) {
      result.travel_time = row.time;
      break;
    }
}

// Initial and final surface: the top of the soil in columns dx wide, the
// highest particle + dx/2, at the runout's start and end — the same rule
// for both, so that where nothing moved they agree (the section's ground
// line is not a multiple of the lattice's row spacing everywhere; it is
// kept as ground_surface).
void surface_profiles(RunoutResult& result, const SphSolver<2>& solver, const core::Section& section,
                      double dx) {
  const std::size_t n_columns = static_cast<std::size_t>(std::ceil((section.x_max() - section.x_min()) / dx));
  result.profile_x.resize(n_columns);
  result.ground_surface.resize(n_columns);
  result.initial_surface.assign(n_columns, section.base());
  result.final_surface.assign(n_columns, section.base());
  for (std::size_t c = 0; c < n_columns; ++c) {
    result.profile_x[c] = section.x_min() + (c + 0.5) * dx;
    result.ground_surface[c] = section.surface_elevation(std::min(result.profile_x[c], section.x_max()));
  }
  const auto raise = [&](std::vector<double>& surface, const Vector<2>& x) {
    const long c = static_cast<long>(std::floor((x[0] - section.x_min()) / dx));
    if (c < 0 || c >= static_cast<long>(n_columns)) return;
    surface[c] = std::max(surface[c], x[1] + 0.5 * dx);
  };
  for (std::size_t i = 0; i < solver.n_soil(); ++i) {
    raise(result.initial_surface, solver.particles().initial_position[i]);
    raise(result.final_surface, solver.particles().position[i]);
  }
}

// Every soil particle at the end (runout.h, final_particles).
void final_particles(RunoutResult& result, const SphSolver<2>& solver) {
  const auto& p = solver.particles();
  for (std::size_t i = 0; i < solver.n_soil(); ++i)
    result.final_particles.push_back({p.initial_position[i][0], p.initial_position[i][1], p.position[i][0],
                                      p.position[i][1], p.plastic_shear_strain[i], static_cast<double>(p.material[i])});
}

}  // namespace

RunoutResult run_runout(const core::Case& study_case, const RunoutOptions& options) {
  const core::SphSettings& config = core::required_sph(study_case, "`slopelab runout`");
  const core::Section& section = study_case.section;
  const auto start = Clock::now();
  RunoutResult result;
  result.threads = omp_get_max_threads();

  // The constitutive models first: a material without the parameters its
  // model needs is reported by name (before the set-up's coarser checks).
  auto runout_models = make_section_models(study_case, config.model, config.strength_factor);
  result.initial_stress = config.initial_stress;
  for (std::size_t m = 0; m < runout_models.size(); ++m)
    result.material_models.emplace_back(section.materials()[m].name, runout_models[m]->name());
  auto loading_models = make_loading_models(study_case, 1.0);

  // Set-up: particles, boundary particles at least 2h deep, walls, solver
  // settings (the same model the SPH strength reduction builds); the
  // initial state settles under the water of t = 0.
  SlopeModel model = build_slope_model(study_case);
  model.settings.nan_injection = options.nan_injection;
  SphSolver<2> solver(std::move(model.soil), std::move(model.boundary), model.settings, std::move(loading_models));
  if (options.pore_pressure)
    solver.set_pore_pressure(core::TimeMappedPorePressure::frozen(options.pore_pressure, 0.0));
  describe_set_up(result, solver, config);

  // The initial state (K0, then settle; or gravity loading), in slices so
  // that progress can be reported — unless a checkpoint is resumed.
  RunoutPhase runout(study_case, options, solver, result);
  if (!runout.resuming()) {
    PhaseProgress progress(options.progress, solver, "gravity loading", config.loading_max_time);
    result.loading = establish_initial_state(solver, section, config, [&] { progress.when_due(); });
    require_at_rest(result.loading, config);
  }

  // The runout, until at rest.
  runout.begin(std::move(runout_models));
  runout.run_until_at_rest();

  // Reduced results.
  reduce_runout(result, solver);
  surface_profiles(result, solver, section, config.dx);
  final_particles(result, solver);
  if (const SnapshotWriter* snapshots = runout.loop().snapshots()) {
    result.xdmf = snapshots->xdmf_path();
    result.n_snapshots = snapshots->n_snapshots();
  }
  result.elapsed_s = seconds_since(start);
  const double run_seconds = runout.loop().run_seconds();
  result.particle_steps_per_second =
      run_seconds > 0.0 ? static_cast<double>(result.n_particles) * runout.loop().run_steps() / run_seconds : 0.0;
  return result;
}

nlohmann::json to_json(const RunoutResult& r) {
  return {
      {"runout_distance", r.runout_distance},
      {"initial_toe", r.initial_toe},
      {"final_toe", r.final_toe},
      {"toe_direction", r.toe_direction},
      {"max_displacement", r.max_displacement},
      {"travel_time", r.travel_time},
      {"initial_height", r.initial_height},
      {"final_height", r.final_height},
      {"at_rest", r.at_rest},
      {"simulated_time", r.simulated_time},
      {"steps", r.steps},
      {"time_step", r.time_step},
      {"sound_speed", r.sound_speed},
      {"particles", r.n_particles},
      {"boundary_particles", r.n_boundary_particles},
      {"dx", r.dx},
      {"smoothing_length", r.smoothing_length},
      {"peak_kinetic_energy", r.peak_kinetic_energy},
      {"wall_reflections", r.wall_reflections},
      {"initial_stress", r.initial_stress},
      {"models", [&] {
         nlohmann::json models = nlohmann::json::object();
         for (const auto& [material, model] : r.material_models) models[material] = model;
         return models;
       }()},
      {"gravity_loading", {{"time", r.loading.time}, {"steps", r.loading.steps},
                           {"at_rest", r.loading.at_rest},
                           {"final_kinetic_energy", r.loading.final_kinetic_energy},
                           {"peak_kinetic_energy", r.loading.peak_kinetic_energy}}},
      {"threads", r.threads},
      {"particle_steps_per_second", r.particle_steps_per_second},
      {"elapsed_s", r.elapsed_s},
      {"snapshots", r.n_snapshots},
      {"checkpoints_written", r.checkpoints_written},
      {"resumed_from", r.resumed_from},
  };
}

}  // namespace slopelab::sph
