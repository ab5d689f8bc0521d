#pragma once
// `slopelab runout`: a section collapses under gravity with its (or a
// reduced) strength until at rest. Reads [sph] (core::SphSettings), builds
// the particles from the section (2D plane strain), loads them by gravity
// (held elastic if asked), then runs with the soil's constitutive model.
//
// Runout distance = toe advance: the toe is where the slope meets the lower
// ground (walking in from the section's end on the toe side while the
// surface stays at that end's elevation); the front is the farthest soil
// particle, on the toe side of it, that has moved (> dx/2) and lies on the
// original ground (above the initial surface − dx/4). Travel time is when
// the front first reached 99 % of its final advance.
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/case.h"
#include "core/non_finite_state.h"
#include "core/pore_pressure_field.h"
#include "sph/analyses/gravity_loading.h"
#include "sph/analyses/phase_progress.h"

namespace slopelab::sph {

struct RunoutOptions {
  // Called about every half second of wall time.
  ProgressCallback progress;
  // Where HDF5 + XDMF snapshots go (every output_interval); empty: none.
  std::filesystem::path snapshot_folder;
  // The checkpoint file, rewritten atomically every sph.checkpoint_interval
  // of simulated runout time (empty or interval 0: none).
  std::filesystem::path checkpoint_file;
  // Continue from checkpoint_file when it exists (else run from the start):
  // the result equals the uninterrupted run's bit for bit for the same
  // thread count (history, surface, particles, snapshots).
  bool resume = false;
  // Pore water (Bui et al. 2009): u at every particle from this field, at
  // the runout's time (t = 0 when the runout starts); during gravity loading
  // the field at t = 0. None: dry.
  std::shared_ptr<const core::PorePressureField> pore_pressure;
  // The particles carry their pore water: u is evaluated at each particle's
  // initial position (a study's runout after failure), not where it is now.
  bool pore_pressure_carried = false;
  // Tests: throw core::CheckpointInterrupted after writing this many checkpoints
  // (0: never), as a run killed right after a checkpoint would stop.
  int stop_after_checkpoints = 0;
  // Tests (--inject-nan): a NaN in the state at this step (core/non_finite_state.h).
  core::NanInjection nan_injection;
};


struct RunoutHistoryRow {
  double time = 0.0;              // s since the start of the runout
  double kinetic_energy = 0.0;    // J/m
  double max_displacement = 0.0;  // m
  double toe_position = 0.0;      // m, x of the front
};

struct RunoutResult {
  std::size_t n_particles = 0;
  std::size_t n_boundary_particles = 0;
  double dx = 0.0, smoothing_length = 0.0, time_step = 0.0, sound_speed = 0.0;
  int threads = 1;
  GravityLoadingResult loading;  // gravity loading, or the damped settle after K0
  std::string initial_stress = "gravity-loading";  // sph.initial_stress
  // The runout's constitutive model of each material (sph_model or sph.model).
  std::vector<std::pair<std::string, std::string>> material_models;
  long steps = 0;
  double simulated_time = 0.0;  // s of runout
  bool at_rest = false;         // false: end_time reached first
  double peak_kinetic_energy = 0.0;
  int toe_direction = 1;        // +1: the slope faces right (runout towards +x)
  double initial_toe = 0.0;     // m
  double final_toe = 0.0;       // m
  double runout_distance = 0.0; // m, |final_toe − initial_toe|
  double max_displacement = 0.0;
  double travel_time = 0.0;     // s
  double initial_height = 0.0;  // m, highest soil above the base
  double final_height = 0.0;
  long wall_reflections = 0;
  double elapsed_s = 0.0;
  double particle_steps_per_second = 0.0;
  std::vector<RunoutHistoryRow> history;
  // Surface profile in columns dx wide centred at profile_x: the section's
  // ground line, and the top of the soil (highest particle + dx/2) at the
  // runout's start and at its end.
  std::vector<double> profile_x, ground_surface, initial_surface, final_surface;  // m
  // Every soil particle at the end: initial x, y, final x, y (m),
  // accumulated plastic shear strain, material index.
  std::vector<std::array<double, 6>> final_particles;
  std::filesystem::path xdmf;  // empty when no snapshots
  std::size_t n_snapshots = 0;
  int checkpoints_written = 0;  // by this process
  double resumed_from = -1.0;   // s of runout time of the checkpoint resumed (−1: none)
};

// Throws core::CaseError for missing [sph] or material data,
// NumericalFailure for numerical trouble (with particle ids, positions and
// the time) and std::runtime_error when gravity loading does not come to rest.
RunoutResult run_runout(const core::Case& study_case, const RunoutOptions& options);

nlohmann::json to_json(const RunoutResult& result);

}  // namespace slopelab::sph
