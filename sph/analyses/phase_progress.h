#pragma once
// Progress of a long SPH analysis phase (gravity loading, runout, shaking):
// a line about every half second of wall time, through the caller's
// callback. Touches no number of the simulation.
#include <algorithm>
#include <functional>
#include <string>
#include <utility>

#include "sph/analyses/wall_clock.h"
#include "sph/numerics/solver.h"

namespace slopelab::sph {

struct RunoutProgress {
  std::string phase;  // "gravity loading" | "runout" | "shaking"
  double time = 0.0;  // s, simulated in this phase
  double end_time = 0.0;
  long steps = 0;
  double steps_per_second = 0.0;
  double kinetic_energy = 0.0;
};

using ProgressCallback = std::function<void(const RunoutProgress&)>;

class PhaseProgress {
 public:
  PhaseProgress(const ProgressCallback& callback, const SphSolver<2>& solver, std::string phase, double end_time)
      : callback_(callback), solver_(solver), phase_(std::move(phase)), end_time_(end_time),
        first_step_(solver.steps()) {}
  void when_due() {
    if (pace_.due()) report();
  }
  void report() const {
    if (!callback_) return;
    RunoutProgress progress;
    progress.phase = phase_;
    progress.time = solver_.time();
    progress.end_time = end_time_;
    progress.steps = solver_.steps() - first_step_;
    progress.steps_per_second = progress.steps / std::max(1e-9, seconds_since(start_));
    progress.kinetic_energy = solver_.kinetic_energy();
    callback_(progress);
  }

 private:
  const ProgressCallback& callback_;
  const SphSolver<2>& solver_;
  std::string phase_;
  double end_time_;
  long first_step_;
  Clock::time_point start_ = Clock::now();
  ReportPace pace_;
};

}  // namespace slopelab::sph
