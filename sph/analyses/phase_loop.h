#pragma once
// What the long SPH phases (the runout, the shaking table) share: the step
// loop with its output and checkpoint cadence, the snapshot series, and the
// checkpoint around the analysis's own bookkeeping. A checkpoint holds the
// solver state, then the analysis's data, then the loop's cadence and the
// snapshot series, so that a resumed loop takes the same decisions at the
// same steps as the run that was stopped.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "sph/analyses/checkpoint.h"
#include "sph/analyses/phase_progress.h"
#include "sph/analyses/wall_clock.h"
#include "sph/numerics/solver.h"
#include "sph/output/snapshot_writer.h"

namespace slopelab::sph {

struct PhaseLoopSettings {
  double output_interval = 0.0;      // s: a history row (and snapshot) this often
  double checkpoint_interval = 0.0;  // s, 0: none
  std::filesystem::path checkpoint_file;  // empty: no checkpoints
  CheckpointIdentity identity;
  int stop_after_checkpoints = 0;  // > 0: stop after that many (tests)
  bool resume = false;             // from checkpoint_file, when it exists
  std::filesystem::path snapshot_folder;  // empty: no snapshots
};

// The analysis's part of the loop.
struct PhaseHooks {
  // After every step, before that step's output: the analysis's own events
  // (energy peaks, failure bands). True ends the loop after the output.
  std::function<bool()> after_step;
  // A history row: at the start and at every output_interval.
  std::function<void()> record;
  // The analysis's bookkeeping in the checkpoint (between the solver state
  // and the loop's cadence), written and read in the same order.
  std::function<void(CheckpointWriter&)> write;
  std::function<void(CheckpointReader&)> read;
};

class PhaseLoop {
 public:
  PhaseLoop(SphSolver<2>& solver, const PhaseLoopSettings& settings, const std::string& input_json,
            PhaseHooks hooks);

  // A resumed phase restores everything from the checkpoint.
  bool resuming() const { return resuming_; }
  void read_checkpoint();
  // The analysis's record and the snapshot.
  void record();
  // Steps until end_time (or the after_step hook's stop); true when the
  // hook stopped it.
  bool run(const std::string& phase, double end_time, const ProgressCallback& progress);

  // Wall seconds and steps of this run's loop (particle steps per second).
  double run_seconds() const { return seconds_since(run_start_); }
  long run_steps() const { return solver_.steps() - first_step_; }
  const SnapshotWriter* snapshots() const { return snapshots_.get(); }
  int checkpoints_written() const { return checkpoint_.written(); }

 private:
  void write_checkpoint();

  SphSolver<2>& solver_;
  PhaseLoopSettings settings_;
  PhaseHooks hooks_;
  AnalysisCheckpoint checkpoint_;
  bool resuming_;
  std::unique_ptr<SnapshotWriter> snapshots_;
  double next_output_;
  double next_checkpoint_;
  Clock::time_point run_start_ = Clock::now();
  long first_step_ = 0;
};

}  // namespace slopelab::sph
