#pragma once
// Strip-footing penetration by SPH (as §3 of the METU footing paper): the case's
// section as soil particles ([sph]), a rigid footing of width B on the
// ground (sph/analyses/rigid_footing.h, [footing] and [footing.sph]) placed on the
// settled ground once the soil has come to rest under its weight
// (sph.initial_stress; as the FE's gravity step with free footing nodes),
// then pushed down at a constant speed with optional local damping. The bearing
// pressure at each settlement is the soil's vertical reaction on the
// footing particles over the footing width in the model (B / 2 in the
// symmetric half model), averaged over each settlement increment
// (footing.settlement / footing.steps) to filter the particle noise; q_u is
// read from that curve by the FE footing's criterion
// (core/bearing_capacity.h).
//
// Without footing.centre_x the section is the symmetric half: the footing's
// centre lies on the left side of the section, whose roller wall (ghost
// particles) is the symmetry plane; the footing's particles continue past
// the wall, so that the soil next to it sees the whole footing.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/bearing_capacity.h"
#include "core/case.h"
#include "core/non_finite_state.h"
#include "core/pore_pressure_field.h"
#include "sph/analyses/gravity_loading.h"

namespace slopelab::sph {

struct SphFootingSample {
  double settlement = 0.0;   // m, mean over the increment
  double pressure = 0.0;     // Pa, gross average pressure under the footing, mean over the increment
  double shear_force = 0.0;  // N/m, horizontal reaction on the model's footing, mean over the increment
  double time = 0.0;         // s of penetration at the increment's end
  double kinetic_energy = 0.0;  // J/m at the increment's end
};

struct SphFootingResult {
  std::vector<SphFootingSample> curve;  // from the state at rest (s = 0)
  core::BearingCapacityReading bearing_capacity;
  bool half_model = true;
  double footing_x_min = 0.0, footing_x_max = 0.0;  // m, the footing's part inside the model
  double footing_bottom = 0.0;                      // m, elevation of its base at s = 0
  double model_width = 0.0;                         // m, B or B / 2
  std::size_t n_soil = 0, n_boundary = 0, n_footing = 0;
  double dx = 0.0, smoothing_length = 0.0, time_step = 0.0, sound_speed = 0.0;
  double stiffness_scale = 1.0;
  GravityLoadingResult loading;
  long penetration_steps = 0;
  double penetration_time = 0.0;    // s, simulated
  double particle_steps = 0.0;      // soil particles × steps, loading and penetration
  double loading_elapsed_s = 0.0;   // s, wall
  double penetration_elapsed_s = 0.0;
  double elapsed_s = 0.0;
  long wall_reflections = 0;
  long footing_reflections = 0;     // soil particles put back out of the footing
  bool reached_final_settlement = false;
  int checkpoints_written = 0;   // by this process
  double resumed_from = -1.0;    // m, settlement of the checkpoint resumed (−1: none)
  std::string stop_reason;
  std::vector<std::string> warnings;
};

struct SphFootingProgress {
  std::string phase;  // "gravity loading" | "penetration"
  double time = 0.0;  // s, simulated in this phase
  double settlement = 0.0, final_settlement = 0.0;  // m
  double pressure = 0.0;  // Pa, last curve point
  long steps = 0;
  double steps_per_second = 0.0;
};

struct SphFootingOptions {
  // Called about every half second of wall time.
  std::function<void(const SphFootingProgress&)> progress;
  // Where the HDF5 + XDMF fields go (the soil at rest and at the end); empty: none.
  std::filesystem::path snapshot_folder;
  // Called with the curve so far after every new curve point (the first at
  // rest, s = 0), so that the caller can write it out and a killed run
  // leaves the curve it had reached.
  std::function<void(const std::vector<SphFootingSample>&)> curve_changed;
  // The checkpoint file, rewritten atomically every sph.checkpoint_interval
  // of simulated penetration time (empty or interval 0: none).
  std::filesystem::path checkpoint_file;
  // Continue from checkpoint_file when it exists (else run from the start):
  // the curve, q_u and the final snapshot equal the uninterrupted run's bit
  // for bit for the same thread count.
  bool resume = false;
  // Tests: throw core::CheckpointInterrupted after writing this many checkpoints
  // (0: never), as a run killed right after a checkpoint would stop.
  int stop_after_checkpoints = 0;
  // Tests (--inject-nan): a NaN in the state at this step (core/non_finite_state.h).
  core::NanInjection nan_injection;
};


// The footing's geometry in a model (exposed for tests): the box of the
// footing and the part of its width the model carries. Throws
// core::CaseError (file:line: footing.KEY: …) for a footing off the
// section or on sloping ground, a half model without the left wall, or a
// footing thinner than the kernel support.
struct FootingPlacement {
  double centre = 0.0, bottom = 0.0, top = 0.0;
  double x_min = 0.0, x_max = 0.0;  // in the model
  bool half_model = true;
};
FootingPlacement place_footing(const core::Case& study_case, const Particles<2>& soil, double dx,
                               double smoothing_length);

// Runs the case's [footing] with --solver sph. Input problems are
// core::CaseError (exit status 2) before any step; a soil that does not
// come to rest is std::runtime_error; a numerical failure during the
// penetration ends the curve there (reported) when it has two points.
SphFootingResult run_sph_strip_footing(const core::Case& study_case,
                                       std::shared_ptr<const core::PorePressureField> water,
                                       const SphFootingOptions& options);

}  // namespace slopelab::sph
