// SPH strip footing: set-up of the footing on the section, rest under
// gravity, penetration at constant speed, the load–settlement curve and q_u.
#include "sph/analyses/strip_footing.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/time_mapped_pore_pressure.h"
#include "core/required_tables.h"
#include "sph/analyses/checkpoint.h"
#include "sph/analyses/initial_state.h"
#include "sph/analyses/rigid_footing.h"
#include "sph/analyses/slope_model.h"
#include "sph/output/snapshot_writer.h"
#include "sph/numerics/solver.h"
#include "sph/analyses/wall_clock.h"

namespace slopelab::sph {

namespace {

// A footing's checkpoint (a runout's, of the same case and format, is refused).
const CheckpointIdentity footing_checkpoint{sph_checkpoint_format, "sph-footing", "an SPH footing",
                                            "[sph] / [footing]"};

std::string format(double value, int precision = 4) {
  std::ostringstream out;
  out << std::setprecision(precision) << value;
  return out.str();
}

// The ground must be level across the footing: the footing is a flat block.
void check_level_ground(const core::Case& study_case, double x_min, double x_max) {
  const core::Section& section = study_case.section;
  const double y = section.surface_elevation(x_min);
  for (const core::Point& vertex : section.surface().vertices())
    if (vertex.x > x_min && vertex.x < x_max && std::abs(vertex.y - y) > 1e-6)
      throw core::footing_error(study_case, study_case.footing->source_line, "width",
                          "the ground under the footing is not level (surface point (" + format(vertex.x) + ", " +
                              format(vertex.y) + ") between its edges; expected level ground under the footing)");
  if (std::abs(section.surface_elevation(x_max) - y) > 1e-6)
    throw core::footing_error(study_case, study_case.footing->source_line, "width",
                        "the ground under the footing is not level (expected level ground under the footing)");
}

// The ground level under the footing in the particle model: where the top
// row of the first n_soil particles with x in [x_min, x_max] ends (their
// centres lie dx/2 below the ground they fill); −∞ if none lies there.
double ground_level_under(const Particles<2>& particles, std::size_t n_soil, const FootingPlacement& placement,
                          double dx) {
  double top = -INFINITY;
  for (std::size_t i = 0; i < n_soil; ++i)
    if (particles.position[i][0] >= placement.x_min && particles.position[i][0] <= placement.x_max)
      top = std::max(top, particles.position[i][1] + 0.5 * dx);
  return top;
}

const core::FootingSettings& required_footing(const core::Case& study_case) {
  if (!study_case.footing)
    throw core::missing_table(study_case.path, "footing", "", "a [footing] table");
  const core::FootingSettings& settings = *study_case.footing;
  if (settings.depth > 0.0 || settings.surcharge > 0.0)
    throw core::footing_error(study_case, settings.source_line, settings.depth > 0.0 ? "depth" : "surcharge",
                        "the SPH footing models a footing on the ground without a surcharge (expected depth = 0 and "
                        "surcharge = 0 with --solver sph; --solver fem applies them as a surcharge)");
  return settings;
}

// The run's case: footing.sph.dx overrides sph.dx.
core::Case footing_run_case(const core::Case& study_case) {
  core::required_sph(study_case, "the SPH footing");
  core::Case run_case = study_case;
  if (study_case.footing->sph.dx) run_case.sph->dx = *study_case.footing->sph.dx;
  return run_case;
}

// The footing run's solver settings on the slope model's: the sound speed
// of the scaled stiffness (unless sph.sound_speed is given), no gravity for
// a weightless soil, and the water of t = 0 throughout.
void adapt_solver_settings(SolverSettings<2>& settings, const core::Case& run_case,
                           std::shared_ptr<const core::PorePressureField> water) {
  const core::SphSettings& config = *run_case.sph;
  if (!config.sound_speed) {
    const double sound_speed = section_sound_speed(run_case.section, run_case.footing->sph.stiffness_scale);
    settings.sound_speed = sound_speed;
    if (!config.max_speed) settings.max_speed = sound_speed;
  }
  if (run_case.footing->weightless) settings.gravity = 0.0;
  if (water) settings.pore_pressure = core::TimeMappedPorePressure::frozen(water, 0.0);
}

void describe_set_up(SphFootingResult& result, const FootingPlacement& placement, const SolverSettings<2>& settings,
                     double dx, double stiffness_scale) {
  result.half_model = placement.half_model;
  result.footing_x_min = placement.x_min;
  result.footing_x_max = placement.x_max;
  result.model_width = placement.x_max - placement.x_min;
  result.dx = dx;
  result.smoothing_length = settings.smoothing_length;
  result.sound_speed = settings.sound_speed;
  result.stiffness_scale = stiffness_scale;
}

// The soil at rest under its weight before the footing is placed (the
// initial state of sph/analyses/initial_state.h); a weightless soil starts at rest,
// unstressed.
GravityLoadingResult rest_under_gravity(SphSolver<2>& solver, const core::Case& run_case) {
  if (!(solver.settings().gravity > 0.0)) {
    GravityLoadingResult weightless;
    weightless.at_rest = true;
    return weightless;
  }
  GravityLoadingResult loading = establish_initial_state(solver, run_case.section, *run_case.sph);
  require_at_rest(loading, *run_case.sph, "SPH footing: the soil did not come to rest under gravity");
  return loading;
}

// The reaction on the footing averaged over a settlement increment: the
// reaction of each step acts over [settlement_before, settlement], weighted
// by its share of the increment.
struct IncrementAverage {
  double sum_force = 0.0, sum_shear = 0.0, sum_settlement = 0.0, sum_weight = 0.0;

  void add(const Vector<2>& force, double settlement_before, double settlement) {
    const double weight = settlement - settlement_before;
    sum_force += weight * force[1];
    sum_shear += weight * force[0];
    sum_settlement += weight * 0.5 * (settlement_before + settlement);
    sum_weight += weight;
  }
  SphFootingSample sample(double model_width, double time, double kinetic_energy) const {
    return {sum_settlement / sum_weight, sum_force / sum_weight / model_width, sum_shear / sum_weight, time,
            kinetic_energy};
  }
  void clear() { sum_force = sum_shear = sum_settlement = sum_weight = 0.0; }
};

// The footing's part of the run: placed on the settled ground, pushed down
// at the speed (ramped up over ramp_settlement: v = speed t / t_ramp with
// t_ramp = 2 ramp_settlement / speed, which covers ramp_settlement) with
// the soil's own models, the curve a point per settlement increment and a
// checkpoint every checkpoint_interval. Everything the loop decides on goes
// into the checkpoint with the solver state, so that a resumed loop takes
// the same decisions at the same steps.
class Penetration {
 public:
  Penetration(const core::Case& study_case, const core::Case& run_case, const SphFootingOptions& options,
              SphSolver<2>& solver, SphFootingResult& result)
      : settings_(*run_case.footing),
        run_case_(run_case),
        config_(*run_case.sph),
        options_(options),
        solver_(solver),
        result_(result),
        checkpoint_(options.checkpoint_file, footing_checkpoint, study_case.input_json, options.stop_after_checkpoints),
        resuming_(options.resume && checkpoint_.exists()) {}

  // A resumed run restores the penetration from the checkpoint: the
  // loading (and its result) is skipped, the footing is placed where the
  // checkpoint says, and the solver state is read after the footing is on.
  bool resuming() const { return resuming_; }
  void read_loading();
  void place(const FootingPlacement& placement, double density);
  void begin();
  void run();
  void finish();

  void report(const std::string& phase, double settlement, double pressure, long steps, double seconds) const;

 private:
  double settlement() const { return -solver_.footing()->displacement()[1]; }
  void add_curve_point();
  void write_checkpoint();
  void read_penetration();

  const core::FootingSettings& settings_;
  const core::Case& run_case_;
  const core::SphSettings& config_;
  const SphFootingOptions& options_;
  SphSolver<2>& solver_;
  SphFootingResult& result_;
  AnalysisCheckpoint checkpoint_;
  bool resuming_;
  std::optional<CheckpointReader> reader_;
  double bottom_ = 0.0;
  std::unique_ptr<SnapshotWriter> snapshots_;
  IncrementAverage average_;
  double increment_ = 0.0;  // of settlement between curve points
  double next_point_ = 0.0;
  double next_checkpoint_ = 0.0;
  long first_step_ = 0;
  Clock::time_point start_;
};

void Penetration::report(const std::string& phase, double settlement, double pressure, long steps,
                         double seconds) const {
  if (!options_.progress) return;
  SphFootingProgress progress;
  progress.phase = phase;
  progress.time = solver_.time();
  progress.settlement = settlement;
  progress.final_settlement = settings_.settlement;
  progress.pressure = pressure;
  progress.steps = steps;
  progress.steps_per_second = steps / std::max(1e-9, seconds);
  options_.progress(progress);
}

void Penetration::read_loading() {
  reader_ = checkpoint_.open();
  checkpoint_.read([&] {
    bottom_ = reader_->get<double>();
    result_.loading = reader_->get<GravityLoadingResult>();
    result_.loading_elapsed_s = reader_->get<double>();
  });
}

// The footing placed on the ground where it came to rest: its base on the
// top of the settled particles under it (or where the checkpoint says).
void Penetration::place(const FootingPlacement& placement, double density) {
  if (!resuming_) {
    const double settled = ground_level_under(solver_.particles(), solver_.n_soil(), placement, config_.dx);
    bottom_ = std::isfinite(settled) ? settled : placement.bottom;
  }
  result_.footing_bottom = bottom_;
  solver_.attach_footing(RigidFooting<2>(Vector<2>(placement.centre - 0.5 * settings_.width, bottom_),
                                         Vector<2>(placement.centre + 0.5 * settings_.width,
                                                   bottom_ + (placement.top - placement.bottom)),
                                         config_.dx, density,
                                         settings_.rough ? FootingInterface::rough : FootingInterface::smooth));
  result_.n_footing = solver_.n_footing();
}

void Penetration::begin() {
  result_.particle_steps += static_cast<double>(solver_.n_soil()) * result_.loading.steps;
  if (!options_.snapshot_folder.empty()) {
    snapshots_ = std::make_unique<SnapshotWriter>(options_.snapshot_folder);
    if (!resuming_) snapshots_->write(solver_.particles(), solver_.n_soil(), 0.0);
  }
  solver_.set_models(
      make_section_models(run_case_, config_.model, config_.strength_factor, settings_.sph.stiffness_scale));
  solver_.restart_from_current_state();
  solver_.set_local_damping(settings_.sph.damping);
  increment_ = settings_.settlement / settings_.steps;
  next_point_ = increment_;
  next_checkpoint_ = config_.checkpoint_interval;
  if (resuming_) {
    read_penetration();
    result_.resumed_from = settlement();
  } else {
    result_.curve.push_back(
        {0.0, solver_.footing_force()[1] / result_.model_width, solver_.footing_force()[0], 0.0, 0.0});
  }
  if (options_.curve_changed) options_.curve_changed(result_.curve);
}

void Penetration::run() {
  const double speed = settings_.sph.speed;
  const double ramp_time = 2.0 * settings_.sph.ramp_settlement / speed;
  first_step_ = solver_.steps();
  start_ = Clock::now();
  ReportPace pace;
  try {
    while (true) {
      const double settlement_before = settlement();
      if (settlement_before >= settings_.settlement - 1e-12 * settings_.settlement) break;
      const double v =
          ramp_time > 0.0 ? speed * std::min(1.0, (solver_.time() + 0.5 * solver_.time_step()) / ramp_time) : speed;
      solver_.set_footing_velocity(Vector<2>(0.0, -v));
      solver_.step();
      const double settlement_after = settlement();
      average_.add(solver_.footing_force(), settlement_before, settlement_after);
      if (settlement_after >= next_point_ - 1e-12 * settings_.settlement) add_curve_point();
      if (config_.checkpoint_interval > 0.0 && checkpoint_.enabled() &&
          solver_.time() >= next_checkpoint_ - 1e-12) {
        next_checkpoint_ += config_.checkpoint_interval;
        write_checkpoint();
      }
      if (options_.progress && pace.due())
        report("penetration", settlement_after, result_.curve.back().pressure, solver_.steps() - first_step_,
               seconds_since(start_));
    }
    result_.reached_final_settlement = true;
  } catch (const NumericalFailure& failure) {
    result_.stop_reason = failure.what();
    result_.warnings.push_back("numerical failure at s = " + format(settlement()) +
                               " m; the curve ends there: " + std::string(failure.what()));
  }
}

void Penetration::add_curve_point() {
  result_.curve.push_back(average_.sample(result_.model_width, solver_.time(), solver_.kinetic_energy()));
  average_.clear();
  next_point_ += increment_;
  if (options_.curve_changed) options_.curve_changed(result_.curve);
}

void Penetration::write_checkpoint() {
  checkpoint_.write(
      [&](CheckpointWriter& writer) {
        writer.put(bottom_);
        writer.put(result_.loading);
        writer.put(result_.loading_elapsed_s);
        solver_.write_state(writer);
        writer.put_vector(result_.curve);
        for (double value : {average_.sum_force, average_.sum_shear, average_.sum_settlement, average_.sum_weight,
                             next_point_, next_checkpoint_})
          writer.put(value);
        SnapshotWriter::put_series(writer, snapshots_.get());
      },
      [&] { return " at s = " + format(settlement()) + " m"; });
  result_.checkpoints_written = checkpoint_.written();
}

void Penetration::read_penetration() {
  CheckpointReader& reader = *reader_;
  checkpoint_.read([&] {
    solver_.read_state(reader);
    result_.curve = reader.get_vector<SphFootingSample>();
    for (double* value : {&average_.sum_force, &average_.sum_shear, &average_.sum_settlement, &average_.sum_weight,
                          &next_point_, &next_checkpoint_})
      *value = reader.get<double>();
    SnapshotWriter::get_series(reader, snapshots_.get());
    AnalysisCheckpoint::expect_end(reader);
    if (result_.curve.empty()) throw CheckpointError("no load-settlement curve");
  });
}

// The run's counts and warnings, the last progress line and snapshot.
void Penetration::finish() {
  result_.penetration_steps = solver_.steps();
  result_.penetration_time = solver_.time();
  result_.penetration_elapsed_s = seconds_since(start_);
  result_.particle_steps += static_cast<double>(solver_.n_soil()) * solver_.steps();
  result_.wall_reflections = solver_.wall_reflections();
  result_.footing_reflections = solver_.footing_reflections();
  if (result_.footing_reflections > 0)
    result_.warnings.push_back(std::to_string(result_.footing_reflections) +
                               " times a soil particle was found inside the footing and put back out (a smaller cfl "
                               "or speed keeps the footing's boundary forces ahead of the soil)");
  report("penetration", settlement(), result_.curve.back().pressure, solver_.steps() - first_step_,
         seconds_since(start_));
  if (snapshots_) snapshots_->write(solver_.particles(), solver_.n_soil(), solver_.time());
}

// q_u from the curve by the FE footing's criterion (core/bearing_capacity.h).
core::BearingCapacityReading read_bearing_capacity(const SphFootingResult& result,
                                                   const core::FootingSettings& settings) {
  if (result.curve.size() < 2)
    throw std::runtime_error("SPH footing: the run failed before the first settlement increment: " +
                             result.stop_reason);
  std::vector<core::LoadSettlementPoint> points;
  for (const SphFootingSample& sample : result.curve) points.push_back({sample.settlement, sample.pressure});
  return core::read_bearing_capacity(points, settings.width, settings.criterion, settings.settlement_ratio);
}

}  // namespace

FootingPlacement place_footing(const core::Case& study_case, const Particles<2>& soil, double dx,
                               double smoothing_length) {
  const core::FootingSettings& settings = *study_case.footing;
  const core::Section& section = study_case.section;
  const int line = settings.source_line;
  FootingPlacement placement;
  placement.half_model = !settings.centre_x.has_value();
  placement.centre = settings.centre_x.value_or(section.x_min());
  const double tolerance = 1e-9 * std::max(1.0, section.x_max() - section.x_min());
  const double left = placement.centre - 0.5 * settings.width, right = placement.centre + 0.5 * settings.width;
  if ((!placement.half_model && left < section.x_min() - tolerance) || right > section.x_max() + tolerance)
    throw core::footing_error(study_case, line, placement.half_model ? "width" : "centre_x",
                        "the footing [" + format(left) + ", " + format(right) + "] m does not lie on the section [" +
                            format(section.x_min()) + ", " + format(section.x_max()) +
                            "] m (expected it inside geometry.surface)");
  const auto& walls = study_case.sph->walls;
  if (placement.half_model && std::find(walls.begin(), walls.end(), "left") == walls.end())
    throw core::CaseError({study_case.path + ":" + std::to_string(std::max(1, study_case.sph->source_line)) +
                           ":1: sph.walls: the symmetric half model of the footing (no footing.centre_x) needs the "
                           "left roller wall (expected \"left\" in sph.walls)"});
  placement.x_min = std::max(left, section.x_min());
  placement.x_max = std::min(right, section.x_max());
  check_level_ground(study_case, placement.x_min, placement.x_max);
  const core::SphFootingSettings& sph = settings.sph;
  if (sph.thickness * dx < 2.0 * smoothing_length - 1e-9 * dx)
    throw core::footing_error(study_case, sph.thickness_line ? sph.thickness_line : sph.source_line, "sph.thickness",
                        std::to_string(sph.thickness) + " rows of dx = " + format(dx) +
                            " m are thinner than the kernel support 2h = " + format(2.0 * smoothing_length) +
                            " m (expected thickness >= " +
                            std::to_string(static_cast<int>(std::ceil(2.0 * smoothing_length / dx - 1e-9))) + ")");
  // The footing's base on the soil particles' top under it: their centres
  // lie dx/2 below the ground they fill, so the base is where the top
  // row's particles end (the soil surface of the particle model).
  const double top = ground_level_under(soil, soil.size(), placement, dx);
  if (!std::isfinite(top))
    throw core::footing_error(study_case, line, "width",
                        "no soil particle lies under the footing (expected a width of at least one spacing dx)");
  placement.bottom = top;
  placement.top = top + sph.thickness * dx;
  return placement;
}

SphFootingResult run_sph_strip_footing(const core::Case& study_case,
                                       std::shared_ptr<const core::PorePressureField> water,
                                       const SphFootingOptions& options) {
  const auto start_time = Clock::now();
  const core::FootingSettings& settings = required_footing(study_case);
  const core::Case run_case = footing_run_case(study_case);
  const core::SphSettings& config = *run_case.sph;
  const double scale = settings.sph.stiffness_scale;
  SlopeModel model = build_slope_model(run_case);
  adapt_solver_settings(model.settings, run_case, water);
  model.settings.nan_injection = options.nan_injection;
  SphFootingResult result;
  const FootingPlacement placement = place_footing(run_case, model.soil, config.dx, model.settings.smoothing_length);
  describe_set_up(result, placement, model.settings, config.dx, scale);
  const double footing_density = model.soil.density[0];

  // Rest under gravity without the footing: the ground is free, as in the
  // FE's gravity step (fem/mechanics/strip_footing.cc). A footing held still on the
  // ground while the soil settled kept the soil under it from relaxing to
  // a free surface (its boundary particles carry any stress of the soil
  // next to them) and the curve started at 15-29 kPa on the sands of the
  // SPH shallow-foundation benchmarks, at -74 kPa (the soil hanging from
  // it) on a stiff elastic layer.
  SphSolver<2> solver(std::move(model.soil), std::move(model.boundary), model.settings,
                      make_loading_models(run_case, config.strength_factor, scale));
  result.n_soil = solver.n_soil();
  result.n_boundary = solver.n_boundary();
  result.time_step = solver.time_step();
  const auto loading_start = Clock::now();
  Penetration penetration(study_case, run_case, options, solver, result);
  if (penetration.resuming()) {
    penetration.read_loading();
  } else {
    penetration.report("gravity loading", 0.0, 0.0, 0, 1.0);
    result.loading = rest_under_gravity(solver, run_case);
    result.loading_elapsed_s = seconds_since(loading_start);
  }

  // Penetration: the footing on the settled ground, pushed to the final
  // settlement (or until a numerical failure ends the curve).
  penetration.place(placement, footing_density);
  penetration.begin();
  penetration.run();
  penetration.finish();
  result.bearing_capacity = read_bearing_capacity(result, settings);
  result.elapsed_s = seconds_since(start_time);
  return result;
}

}  // namespace slopelab::sph
