#pragma once
// `slopelab seismic --solver sph`: a slope on a shaking table (the GEOMATE
// seismic paper). The section's particles are built and
// loaded as for the runout (gravity loading or K0: gravity first); then the
// base, its boundary particles and the roller walls move as one rigid box
// with the table's displacement from [earthquake] (SphSolver::
// attach_moving_box: the GEOMATE paper's moving walls, eq. 9 and 12-13), and
// the soil responds with its constitutive model (Drucker–Prager with the
// material's dilatancy ψ) for the motion's duration plus
// seismic.sph_after_time.
//
// Everything is measured relative to the table (the box), as lasers fixed
// to the soil box measure: the sensors (the particle nearest to each
// sensor's point at the start), the crest settlement (the mean vertical
// displacement of the particles within 2 dx of the crest), the toe advance
// (the farthest moved particle beyond the toe on the original ground, as
// the runout's front), and the successive failure surfaces: the particles
// whose plastic shear strain grew by seismic.failure_strain or more within
// each seismic.failure_interval.
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/case.h"
#include "core/non_finite_state.h"
#include "sph/analyses/gravity_loading.h"
#include "sph/analyses/phase_progress.h"

namespace slopelab::sph {

struct ShakingOptions {
  ProgressCallback progress;  // about every half second of wall time
  std::filesystem::path snapshot_folder;  // HDF5 + XDMF every sph.output_interval; empty: none
  // Rewritten atomically every sph.checkpoint_interval of shaking time
  // (empty or interval 0: none); resume continues from it bit for bit for
  // the same thread count.
  std::filesystem::path checkpoint_file;
  bool resume = false;
  int stop_after_checkpoints = 0;  // tests: core::CheckpointInterrupted after this many
  core::NanInjection nan_injection;
};

struct ShakingHistoryRow {
  double time = 0.0;                // s since the shaking started
  double table_acceleration = 0.0;  // m/s², horizontal (towards +x)
  double table_velocity = 0.0;      // m/s
  double table_displacement = 0.0;  // m
  double kinetic_energy = 0.0;      // J/m, relative to the table
  double max_displacement = 0.0;    // m, relative to the table
  double crest_settlement = 0.0;    // m, positive down
  double crest_horizontal = 0.0;    // m, towards the toe
  double toe_advance = 0.0;         // m
};

struct ShakingSensorTrace {
  std::string name, direction;  // direction: "horizontal" | "vertical"
  double x = 0.0, y = 0.0;      // m, the sensor's point
  std::int64_t particle_id = -1;
  double particle_x = 0.0, particle_y = 0.0;  // m, that particle at the start
  std::vector<double> displacement;           // m, one per history row
  // A horizontal sensor: the first resonance of the amplification of its
  // motion over the table's (core::first_resonance), scanned from 2 / T to
  // a quarter of the history's sampling rate; none when nothing rises
  // above twice the table's motion (a layer's first natural frequency when
  // the sensor is on its surface).
  std::optional<double> first_resonance;  // Hz
};

// One interval's failure band: the particles whose plastic shear strain
// grew by failure_strain or more within [start, end).
struct FailureBand {
  double start = 0.0, end = 0.0;  // s
  std::size_t particles = 0;
  // How far behind the crest (away from the face) the band reaches at the
  // top, from the particles' initial positions; 0 without particles.
  double reach_behind_crest = 0.0;  // m
  double lowest_elevation = 0.0;    // m, of its deepest particle (initial position)
};

struct ShakingResult {
  std::size_t n_particles = 0, n_boundary_particles = 0;
  double dx = 0.0, smoothing_length = 0.0, time_step = 0.0, sound_speed = 0.0;
  int threads = 1;
  GravityLoadingResult loading;
  std::string initial_stress;
  std::vector<std::pair<std::string, std::string>> material_models;  // material → SPH model
  std::vector<std::pair<std::string, double>> dilatancy_angles;      // material → ψ (deg)
  std::string motion_description, polarity;  // "as-recorded" | "reversed"
  double motion_duration = 0.0, after_time = 0.0;  // s
  double peak_table_acceleration = 0.0, peak_table_velocity = 0.0, peak_table_displacement = 0.0;
  double final_table_displacement = 0.0;  // m, where the table ends
  int toe_direction = 1;  // +1: the face looks towards +x
  double crest_x = 0.0, crest_y = 0.0, initial_toe = 0.0;
  long steps = 0;
  double simulated_time = 0.0;
  std::vector<ShakingHistoryRow> history;
  std::vector<ShakingSensorTrace> sensors;
  double failure_interval = 0.0, failure_strain = 0.0;
  std::vector<FailureBand> bands;
  // Plastic shear strain gained in each interval, per soil particle in id
  // order (band_strain[k][id]).
  std::vector<std::vector<double>> band_strain;
  std::vector<std::array<double, 2>> initial_positions_by_id;  // m, at the shaking's start
  // Every soil particle at the end: initial x, y; final x, y relative to the
  // table (m); plastic shear strain; material index.
  std::vector<std::array<double, 6>> final_particles;
  double final_crest_settlement = 0.0, final_toe_advance = 0.0, final_max_displacement = 0.0;
  // The crest's permanent displacement, |(horizontal, vertical)| at the end.
  double final_crest_displacement = 0.0;
  long wall_reflections = 0;
  std::filesystem::path xdmf;
  std::size_t n_snapshots = 0;
  int checkpoints_written = 0;
  double resumed_from = -1.0;
  double elapsed_s = 0.0, particle_steps_per_second = 0.0;
};

// Throws core::CaseError for a case without [sph] or [earthquake], sensors
// outside the soil or missing material data; NumericalFailure and
// core::NonFiniteState for numerical trouble (where and when);
// std::runtime_error when the gravity loading does not come to rest.
ShakingResult run_shaking_table(const core::Case& study_case, const ShakingOptions& options);

nlohmann::json to_json(const ShakingResult& result);

}  // namespace slopelab::sph
