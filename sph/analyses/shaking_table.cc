// The shaking-table analysis from a case: the slope model as for the
// runout, its initial state, the box moved with the table's displacement,
// and what is measured in the box meanwhile (sensors, crest, toe, failure
// bands).
#include "sph/analyses/shaking_table.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/ground_motion.h"
#include "core/schema_builders.h"
#include "core/spectrum.h"
#include "core/required_tables.h"
#include "sph/analyses/checkpoint.h"
#include "sph/analyses/initial_state.h"
#include "sph/analyses/phase_loop.h"
#include "sph/analyses/slope_model.h"
#include "sph/analyses/wall_clock.h"
#include "sph/models/constitutive_model.h"
#include "sph/numerics/solver.h"
#include "sph/output/snapshot_writer.h"

namespace slopelab::sph {

namespace {

const core::EarthquakeSettings& required_earthquake(const core::Case& study_case) {
  if (!study_case.earthquake)
    throw core::missing_table(study_case.path, "earthquake", "`slopelab seismic --solver sph`",
                              "an [earthquake] table with the table's motion: record, sine or pulse");
  return *study_case.earthquake;
}

// The table's motion on the run's clock (t = 0: the shaking starts at the
// motion's first sample): horizontal along x (reversed with polarity =
// "reversed"), vertical upwards.
class TableClock {
 public:
  TableClock(const core::GroundMotion& motion, double sign)
      : start_(motion.time.empty() ? 0.0 : motion.time.front()), sign_(sign),
        horizontal_(core::integrate_table_motion(motion.time, motion.horizontal)) {
    if (motion.has_vertical()) vertical_ = core::integrate_table_motion(motion.time, motion.vertical);
  }
  core::TableState horizontal(double t) const {
    core::TableState state = core::table_state_at(horizontal_, start_ + t);
    state.acceleration *= sign_;
    state.velocity *= sign_;
    state.displacement *= sign_;
    return state;
  }
  Vector<2> displacement(double t) const {
    if (t <= 0.0) return Vector<2>::Zero();
    return Vector<2>(horizontal(t).displacement,
                     vertical_.time.empty() ? 0.0 : core::table_state_at(vertical_, start_ + t).displacement);
  }
  const core::TableMotion& horizontal_motion() const { return horizontal_; }
  double sign() const { return sign_; }

 private:
  double start_;
  double sign_;
  core::TableMotion horizontal_, vertical_;
};

// Index of every soil particle by its id (the solver re-sorts them).
std::vector<std::size_t> index_by_id(const SphSolver<2>& solver) {
  const auto& ids = solver.particles().id;
  std::int64_t largest = -1;
  for (std::size_t i = 0; i < solver.n_soil(); ++i) largest = std::max(largest, ids[i]);
  std::vector<std::size_t> index(static_cast<std::size_t>(largest + 1), solver.n_soil());
  for (std::size_t i = 0; i < solver.n_soil(); ++i) index[static_cast<std::size_t>(ids[i])] = i;
  return index;
}

// Displacement of soil particle i relative to the table since the start.
Vector<2> relative_displacement(const SphSolver<2>& solver, std::size_t i, const Vector<2>& table_at_start) {
  const auto& p = solver.particles();
  return p.position[i] - p.initial_position[i] - (solver.box_displacement() - table_at_start);
}

// The sensors' particles: the nearest soil particle to each point, within
// 2 dx (else the point is not in the soil: an input error at its line).
std::vector<ShakingSensorTrace> place_sensors(const core::Case& study_case, const SphSolver<2>& solver) {
  std::vector<ShakingSensorTrace> traces;
  if (!study_case.seismic) return traces;
  const auto& p = solver.particles();
  const double dx = solver.settings().dx;
  std::vector<std::string> errors;
  for (const core::SeismicSettings::Sensor& sensor : study_case.seismic->sensors) {
    const Vector<2> point(sensor.x, sensor.y);
    std::size_t nearest = 0;
    double nearest_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < solver.n_soil(); ++i) {
      const double distance = (p.position[i] - point).norm();
      if (distance < nearest_distance) {
        nearest_distance = distance;
        nearest = i;
      }
    }
    if (!(nearest_distance <= 2.0 * dx)) {
      errors.push_back(study_case.path + ":" + std::to_string(sensor.source_line) + ":1: seismic.sensors.x: sensor '" +
                       sensor.name + "' at (" + core::schema::format_number(sensor.x) + ", " + core::schema::format_number(sensor.y) +
                       ") m is " + core::schema::format_number(nearest_distance) +
                       " m from the nearest soil particle (expected a point in the soil or on its surface, within "
                       "2 dx = " + core::schema::format_number(2.0 * dx) + " m of a particle)");
      continue;
    }
    ShakingSensorTrace trace;
    trace.name = sensor.name;
    trace.direction = sensor.direction;
    trace.x = sensor.x;
    trace.y = sensor.y;
    trace.particle_id = p.id[nearest];
    trace.particle_x = p.position[nearest][0];
    trace.particle_y = p.position[nearest][1];
    traces.push_back(trace);
  }
  if (!errors.empty()) throw core::CaseError(errors);
  return traces;
}

// The shaking: from the settled state, the box moved with the table until
// the motion's end + after_time, measuring at every output_interval and
// closing a failure band at every failure_interval (PhaseLoop). The sensors'
// traces and the bands go into the checkpoint with the history, so that a
// resumed run takes the same decisions at the same steps.
class ShakingPhase {
 public:
  ShakingPhase(const core::Case& study_case, const ShakingOptions& options, SphSolver<2>& solver,
               const TableClock& table, ShakingResult& result)
      : section_(study_case.section),
        config_(*study_case.sph),
        options_(options),
        solver_(solver),
        table_(table),
        result_(result),
        loop_(solver, loop_settings(config_, options), study_case.input_json,
              {[this] { return close_band_when_due(); }, [this] { record(); },
               [this](CheckpointWriter& writer) { write_bookkeeping(writer); },
               [this](CheckpointReader& reader) { read_bookkeeping(reader); }}) {}

  bool resuming() const { return loop_.resuming(); }
  void begin(std::vector<std::unique_ptr<ConstitutiveModel>> models, std::vector<ShakingSensorTrace> sensors);
  void run();
  const PhaseLoop& loop() const { return loop_; }
  double end_time() const { return result_.motion_duration + result_.after_time; }

 private:
  static PhaseLoopSettings loop_settings(const core::SphSettings& config, const ShakingOptions& options) {
    return {config.output_interval, config.checkpoint_interval, options.checkpoint_file,
            {sph_checkpoint_format, "sph-shaking", "an SPH shaking table", "[sph] / [earthquake] / [seismic]"},
            options.stop_after_checkpoints, options.resume, options.snapshot_folder};
  }
  void choose_crest_particles();
  void record();
  bool close_band_when_due();
  void close_band();
  double toe_advance(const std::vector<std::size_t>& index) const;
  void write_bookkeeping(CheckpointWriter& writer) const;
  void read_bookkeeping(CheckpointReader& reader);

  const core::Section& section_;
  const core::SphSettings& config_;
  const ShakingOptions& options_;
  SphSolver<2>& solver_;
  const TableClock& table_;
  ShakingResult& result_;
  std::vector<std::int64_t> crest_ids_;
  std::vector<double> strain_at_band_start_;  // by id
  double next_band_ = 0.0;
  PhaseLoop loop_;
};

void ShakingPhase::begin(std::vector<std::unique_ptr<ConstitutiveModel>> models,
                         std::vector<ShakingSensorTrace> sensors) {
  solver_.set_models(std::move(models));
  solver_.set_local_damping(0.0);
  const SlopeFace face = find_slope_face(section_);
  result_.toe_direction = section_.faces_left() ? -1 : +1;
  result_.crest_x = face.crest.x;
  result_.crest_y = face.crest.y;
  result_.initial_toe = face.toe.x;
  next_band_ = result_.failure_interval;
  if (loop_.resuming()) {
    solver_.attach_moving_box([this](double t) { return table_.displacement(t); });
    loop_.read_checkpoint();
    choose_crest_particles();
    result_.resumed_from = solver_.time();
  } else {
    solver_.restart_from_current_state();
    solver_.attach_moving_box([this](double t) { return table_.displacement(t); });
    choose_crest_particles();
    result_.sensors = std::move(sensors);
    const auto index = index_by_id(solver_);
    strain_at_band_start_.assign(index.size(), 0.0);
    for (std::size_t id = 0; id < index.size(); ++id)
      if (index[id] < solver_.n_soil()) strain_at_band_start_[id] = solver_.particles().plastic_shear_strain[index[id]];
    loop_.record();
  }
}

// The particles within 2 dx of the crest at the start (initial positions,
// which the solver keeps for every particle).
void ShakingPhase::choose_crest_particles() {
  crest_ids_.clear();
  const auto& p = solver_.particles();
  const Vector<2> crest(result_.crest_x, result_.crest_y);
  for (std::size_t i = 0; i < solver_.n_soil(); ++i)
    if ((p.initial_position[i] - crest).norm() <= 2.0 * config_.dx) crest_ids_.push_back(p.id[i]);
  std::sort(crest_ids_.begin(), crest_ids_.end());
}

void ShakingPhase::run() {
  loop_.run("shaking", end_time(), options_.progress);
  if (result_.history.back().time < solver_.time()) loop_.record();
  if (result_.bands.empty() || result_.bands.back().end < solver_.time() - 1e-12) close_band();
  result_.checkpoints_written = loop_.checkpoints_written();
}

bool ShakingPhase::close_band_when_due() {
  if (solver_.time() >= next_band_ - 1e-12) {
    close_band();
    next_band_ += result_.failure_interval;
  }
  return false;
}

// The front: the farthest moved particle on the toe side of the toe on the
// original ground (as the runout's), in the frame of the table.
double ShakingPhase::toe_advance(const std::vector<std::size_t>& index) const {
  const auto& p = solver_.particles();
  const double dx = config_.dx;
  const int direction = result_.toe_direction;
  double front = result_.initial_toe;
  for (std::size_t id = 0; id < index.size(); ++id) {
    const std::size_t i = index[id];
    if (i >= solver_.n_soil()) continue;
    const Vector<2> moved = relative_displacement(solver_, i, Vector<2>::Zero());
    const Vector<2> x = p.initial_position[i] + moved;
    if ((x[0] - front) * direction <= 0.0 || moved.norm() <= 0.5 * dx) continue;
    const double ground = section_.surface_elevation(std::clamp(x[0], section_.x_min(), section_.x_max()));
    if (x[1] > ground - 0.25 * dx) front = x[0];
  }
  return std::abs(front - result_.initial_toe);
}

void ShakingPhase::record() {
  const auto index = index_by_id(solver_);
  ShakingHistoryRow row;
  row.time = solver_.time();
  const core::TableState table = table_.horizontal(solver_.time());
  row.table_acceleration = table.acceleration;
  row.table_velocity = table.velocity;
  row.table_displacement = table.displacement;
  row.kinetic_energy = solver_.kinetic_energy();
  row.max_displacement = solver_.max_displacement();
  double vertical = 0.0, horizontal = 0.0;
  for (std::int64_t id : crest_ids_) {
    const Vector<2> moved = relative_displacement(solver_, index[static_cast<std::size_t>(id)], Vector<2>::Zero());
    vertical += moved[1];
    horizontal += moved[0];
  }
  if (!crest_ids_.empty()) {
    row.crest_settlement = -vertical / crest_ids_.size();
    row.crest_horizontal = result_.toe_direction * horizontal / crest_ids_.size();
  }
  row.toe_advance = toe_advance(index);
  result_.history.push_back(row);
  for (ShakingSensorTrace& sensor : result_.sensors) {
    const Vector<2> moved =
        relative_displacement(solver_, index[static_cast<std::size_t>(sensor.particle_id)], Vector<2>::Zero());
    sensor.displacement.push_back(sensor.direction == "vertical" ? moved[1] : moved[0]);
  }
}

// The band of the interval now ending: who gained failure_strain or more.
void ShakingPhase::close_band() {
  const auto index = index_by_id(solver_);
  const auto& p = solver_.particles();
  FailureBand band;
  band.start = result_.bands.empty() ? 0.0 : result_.bands.back().end;
  band.end = solver_.time();
  band.lowest_elevation = std::numeric_limits<double>::infinity();
  std::vector<double> gained(index.size(), 0.0);
  for (std::size_t id = 0; id < index.size(); ++id) {
    const std::size_t i = index[id];
    if (i >= solver_.n_soil()) continue;
    gained[id] = p.plastic_shear_strain[i] - strain_at_band_start_[id];
    strain_at_band_start_[id] = p.plastic_shear_strain[i];
    if (gained[id] < result_.failure_strain) continue;
    ++band.particles;
    const Vector<2>& x0 = p.initial_position[i];
    band.reach_behind_crest = std::max(band.reach_behind_crest, (result_.crest_x - x0[0]) * result_.toe_direction);
    band.lowest_elevation = std::min(band.lowest_elevation, x0[1]);
  }
  if (band.particles == 0) band.lowest_elevation = 0.0;
  result_.bands.push_back(band);
  result_.band_strain.push_back(std::move(gained));
}

void ShakingPhase::write_bookkeeping(CheckpointWriter& writer) const {
  writer.put(result_.loading);
  writer.put(next_band_);
  writer.put_vector(result_.history);
  writer.put<std::uint64_t>(result_.sensors.size());
  for (const ShakingSensorTrace& sensor : result_.sensors) {
    writer.put<std::int64_t>(sensor.particle_id);
    writer.put(sensor.particle_x);
    writer.put(sensor.particle_y);
    writer.put_vector(sensor.displacement);
  }
  writer.put_vector(result_.bands);
  writer.put<std::uint64_t>(result_.band_strain.size());
  for (const auto& strain : result_.band_strain) writer.put_vector(strain);
  writer.put_vector(strain_at_band_start_);
}

void ShakingPhase::read_bookkeeping(CheckpointReader& reader) {
  result_.loading = reader.get<GravityLoadingResult>();
  next_band_ = reader.get<double>();
  result_.history = reader.get_vector<ShakingHistoryRow>();
  // The sensors are the case's (their names and points); the particles
  // they follow and their traces are the checkpoint's.
  if (reader.get<std::uint64_t>() != result_.sensors.size())
    throw CheckpointError("checkpoint with another number of sensors (not the same case)");
  for (ShakingSensorTrace& sensor : result_.sensors) {
    sensor.particle_id = reader.get<std::int64_t>();
    sensor.particle_x = reader.get<double>();
    sensor.particle_y = reader.get<double>();
    sensor.displacement = reader.get_vector<double>();
    if (sensor.displacement.size() != result_.history.size())
      throw CheckpointError("checkpoint with inconsistent sensor traces");
  }
  result_.bands = reader.get_vector<FailureBand>();
  const auto n_bands = reader.get<std::uint64_t>();
  if (n_bands != result_.bands.size()) throw CheckpointError("checkpoint with inconsistent failure bands");
  result_.band_strain.clear();
  for (std::uint64_t k = 0; k < n_bands; ++k) result_.band_strain.push_back(reader.get_vector<double>());
  strain_at_band_start_ = reader.get_vector<double>();
}

void describe_motion(ShakingResult& result, const core::EarthquakeSettings& earthquake, const TableClock& table,
                     const std::string& polarity) {
  result.motion_description = earthquake.motion.description;
  result.polarity = polarity;
  result.motion_duration = earthquake.motion.duration();
  const core::TableMotion& motion = table.horizontal_motion();
  result.peak_table_acceleration = core::peak_magnitude(motion.acceleration);
  result.peak_table_velocity = core::peak_magnitude(motion.velocity);
  result.peak_table_displacement = core::peak_magnitude(motion.displacement);
  result.final_table_displacement = table.sign() * (motion.displacement.empty() ? 0.0 : motion.displacement.back());
}

// The first resonance of every horizontal sensor (ShakingSensorTrace).
void find_resonances(ShakingResult& result) {
  if (result.history.size() < 16) return;
  std::vector<double> time, table;
  for (const ShakingHistoryRow& row : result.history) {
    time.push_back(row.time);
    table.push_back(row.table_acceleration);
  }
  const double duration = time.back() - time.front();
  const double sampling = (time.size() - 1) / duration;
  const double lowest = 2.0 / duration, highest = 0.25 * sampling;
  if (!(highest > lowest)) return;
  // Steps of a twentieth of the spectrum's resolution 1/T.
  const int steps = static_cast<int>(std::min(20000.0, std::ceil((highest - lowest) * duration * 20.0)));
  for (ShakingSensorTrace& sensor : result.sensors)
    if (sensor.direction == "horizontal")
      sensor.first_resonance = core::first_resonance(time, table, sensor.displacement, lowest, highest, steps);
}

void reduce_shaking(ShakingResult& result, const SphSolver<2>& solver) {
  find_resonances(result);
  result.steps = solver.steps();
  result.simulated_time = solver.time();
  result.final_crest_settlement = result.history.back().crest_settlement;
  result.final_toe_advance = result.history.back().toe_advance;
  result.final_crest_displacement =
      std::hypot(result.history.back().crest_settlement, result.history.back().crest_horizontal);
  result.final_max_displacement = solver.max_displacement();
  result.wall_reflections = solver.wall_reflections();
  const auto& p = solver.particles();
  const auto index = index_by_id(solver);
  for (std::size_t id = 0; id < index.size(); ++id) {
    const std::size_t i = index[id];
    result.initial_positions_by_id.push_back(
        i < solver.n_soil() ? std::array<double, 2>{p.initial_position[i][0], p.initial_position[i][1]}
                            : std::array<double, 2>{NAN, NAN});
  }
  for (std::size_t i = 0; i < solver.n_soil(); ++i) {
    const Vector<2> x = p.initial_position[i] + relative_displacement(solver, i, Vector<2>::Zero());
    result.final_particles.push_back({p.initial_position[i][0], p.initial_position[i][1], x[0], x[1],
                                      p.plastic_shear_strain[i], static_cast<double>(p.material[i])});
  }
}

}  // namespace

ShakingResult run_shaking_table(const core::Case& study_case, const ShakingOptions& options) {
  const core::SphSettings& config = core::required_sph(study_case, "`slopelab seismic --solver sph`");
  const core::EarthquakeSettings& earthquake = required_earthquake(study_case);
  const core::SeismicSettings seismic = study_case.seismic.value_or(core::SeismicSettings{});
  const core::Section& section = study_case.section;
  const auto start = Clock::now();
  ShakingResult result;
  result.threads = omp_get_max_threads();
  result.after_time = seismic.sph_after_time;
  result.failure_interval = seismic.failure_interval;
  result.failure_strain = seismic.failure_strain;

  // The soil's models (Drucker–Prager with each material's ψ, or its
  // sph_model) first: missing parameters are reported by material.
  auto shaking_models = make_section_models(study_case, config.model, config.strength_factor);
  result.initial_stress = config.initial_stress;
  for (std::size_t m = 0; m < shaking_models.size(); ++m) {
    result.material_models.emplace_back(section.materials()[m].name, shaking_models[m]->name());
    result.dilatancy_angles.emplace_back(section.materials()[m].name,
                                         section.materials()[m].dilatancy_angle * 180.0 / M_PI);
  }
  auto loading_models = make_loading_models(study_case, 1.0);

  // The table: the record as recorded, or reversed when [seismic] asks for
  // that polarity alone ("both" is for the sliding block: one SPH run is
  // the recorded motion).
  const std::string polarity = seismic.polarity == "reversed" ? "reversed" : "as-recorded";
  const TableClock table(earthquake.motion, polarity == "reversed" ? -1.0 : 1.0);
  describe_motion(result, earthquake, table, polarity);

  SlopeModel model = build_slope_model(study_case);
  model.settings.nan_injection = options.nan_injection;
  SphSolver<2> solver(std::move(model.soil), std::move(model.boundary), model.settings, std::move(loading_models));
  std::vector<ShakingSensorTrace> sensors = place_sensors(study_case, solver);
  result.n_particles = solver.n_soil();
  result.n_boundary_particles = solver.n_boundary();
  result.dx = config.dx;
  result.smoothing_length = solver.settings().smoothing_length;
  result.time_step = solver.time_step();
  result.sound_speed = solver.settings().sound_speed;

  // Gravity first (the initial state at rest), then the shaking.
  ShakingPhase shaking(study_case, options, solver, table, result);
  if (shaking.resuming()) {
    result.sensors = sensors;  // the case's; their traces come from the checkpoint
  } else {
    PhaseProgress progress(options.progress, solver, "gravity loading", config.loading_max_time);
    result.loading = establish_initial_state(solver, section, config, [&] { progress.when_due(); });
    require_at_rest(result.loading, config);
  }
  shaking.begin(std::move(shaking_models), std::move(sensors));
  shaking.run();

  reduce_shaking(result, solver);
  if (const SnapshotWriter* snapshots = shaking.loop().snapshots()) {
    result.xdmf = snapshots->xdmf_path();
    result.n_snapshots = snapshots->n_snapshots();
  }
  result.elapsed_s = seconds_since(start);
  const double run_seconds = shaking.loop().run_seconds();
  result.particle_steps_per_second =
      run_seconds > 0.0 ? static_cast<double>(result.n_particles) * shaking.loop().run_steps() / run_seconds : 0.0;
  return result;
}

nlohmann::json to_json(const ShakingResult& r) {
  nlohmann::json models = nlohmann::json::object(), dilatancy = nlohmann::json::object();
  for (const auto& [material, name] : r.material_models) models[material] = name;
  for (const auto& [material, angle] : r.dilatancy_angles) dilatancy[material] = angle;
  nlohmann::json sensors = nlohmann::json::array();
  for (const ShakingSensorTrace& s : r.sensors)
    sensors.push_back({{"name", s.name}, {"direction", s.direction}, {"point", {s.x, s.y}},
                       {"particle", {s.particle_x, s.particle_y}},
                       {"final_displacement", s.displacement.empty() ? 0.0 : s.displacement.back()},
                       {"peak_displacement", core::peak_magnitude(s.displacement)},
                       {"first_resonance_hz", s.first_resonance ? nlohmann::json(*s.first_resonance) : nlohmann::json()}});
  nlohmann::json bands = nlohmann::json::array();
  for (const FailureBand& b : r.bands)
    bands.push_back({{"start", b.start}, {"end", b.end}, {"particles", b.particles},
                     {"reach_behind_crest", b.reach_behind_crest}, {"lowest_elevation", b.lowest_elevation}});
  std::size_t active_intervals = 0;
  double widest_reach = 0.0;
  for (const FailureBand& b : r.bands) {
    if (b.particles > 0) ++active_intervals;
    widest_reach = std::max(widest_reach, b.reach_behind_crest);
  }
  return {
      {"motion", {{"description", r.motion_description}, {"polarity", r.polarity},
                  {"duration", r.motion_duration}, {"integration", core::motion_integration_method},
                  {"peak_table_acceleration", r.peak_table_acceleration},
                  {"peak_table_velocity", r.peak_table_velocity},
                  {"peak_table_displacement", r.peak_table_displacement},
                  {"final_table_displacement", r.final_table_displacement}}},
      {"after_time", r.after_time},
      {"crest_settlement", r.final_crest_settlement},
      {"crest_displacement", r.final_crest_displacement},
      {"toe_advance", r.final_toe_advance},
      {"max_displacement", r.final_max_displacement},
      {"crest", {r.crest_x, r.crest_y}},
      {"initial_toe", r.initial_toe},
      {"toe_direction", r.toe_direction},
      {"sensors", sensors},
      {"failure_bands", {{"interval", r.failure_interval}, {"strain", r.failure_strain},
                         {"intervals_with_a_band", active_intervals}, {"widest_reach_behind_crest", widest_reach},
                         {"bands", bands}}},
      {"models", models},
      {"dilatancy_angle_deg", dilatancy},
      {"initial_stress", r.initial_stress},
      {"gravity_loading", {{"time", r.loading.time}, {"steps", r.loading.steps}, {"at_rest", r.loading.at_rest},
                           {"final_kinetic_energy", r.loading.final_kinetic_energy},
                           {"peak_kinetic_energy", r.loading.peak_kinetic_energy}}},
      {"simulated_time", r.simulated_time},
      {"steps", r.steps},
      {"time_step", r.time_step},
      {"sound_speed", r.sound_speed},
      {"particles", r.n_particles},
      {"boundary_particles", r.n_boundary_particles},
      {"dx", r.dx},
      {"smoothing_length", r.smoothing_length},
      {"wall_reflections", r.wall_reflections},
      {"threads", r.threads},
      {"particle_steps_per_second", r.particle_steps_per_second},
      {"elapsed_s", r.elapsed_s},
      {"snapshots", r.n_snapshots},
      {"checkpoints_written", r.checkpoints_written},
      {"resumed_from", r.resumed_from},
  };
}

}  // namespace slopelab::sph
