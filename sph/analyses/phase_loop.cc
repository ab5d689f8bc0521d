#include "sph/analyses/phase_loop.h"

#include <utility>

namespace slopelab::sph {

PhaseLoop::PhaseLoop(SphSolver<2>& solver, const PhaseLoopSettings& settings, const std::string& input_json,
                     PhaseHooks hooks)
    : solver_(solver),
      settings_(settings),
      hooks_(std::move(hooks)),
      checkpoint_(settings.checkpoint_file, settings.identity, input_json, settings.stop_after_checkpoints),
      resuming_(settings.resume && checkpoint_.exists()),
      next_output_(settings.output_interval),
      next_checkpoint_(settings.checkpoint_interval) {
  if (!settings.snapshot_folder.empty()) snapshots_ = std::make_unique<SnapshotWriter>(settings.snapshot_folder);
}

void PhaseLoop::record() {
  hooks_.record();
  if (snapshots_) snapshots_->write(solver_.particles(), solver_.n_soil(), solver_.time());
}

bool PhaseLoop::run(const std::string& phase, double end_time, const ProgressCallback& progress_callback) {
  run_start_ = Clock::now();
  first_step_ = solver_.steps();
  PhaseProgress progress(progress_callback, solver_, phase, end_time);
  while (solver_.time() < end_time - 1e-12) {
    solver_.step();
    const bool stop = hooks_.after_step && hooks_.after_step();
    if (solver_.time() >= next_output_ - 1e-12) {
      record();
      next_output_ += settings_.output_interval;
    }
    if (stop) return true;
    if (settings_.checkpoint_interval > 0.0 && checkpoint_.enabled() &&
        solver_.time() >= next_checkpoint_ - 1e-12) {
      next_checkpoint_ += settings_.checkpoint_interval;
      write_checkpoint();
    }
    progress.when_due();
  }
  return false;
}

void PhaseLoop::write_checkpoint() {
  checkpoint_.write(
      [&](CheckpointWriter& writer) {
        solver_.write_state(writer);
        hooks_.write(writer);
        writer.put(next_output_);
        writer.put(next_checkpoint_);
        SnapshotWriter::put_series(writer, snapshots_.get());
      },
      [&] { return " at t = " + std::to_string(solver_.time()) + " s"; });
}

void PhaseLoop::read_checkpoint() {
  CheckpointReader reader = checkpoint_.open();
  checkpoint_.read([&] {
    solver_.read_state(reader);
    hooks_.read(reader);
    next_output_ = reader.get<double>();
    next_checkpoint_ = reader.get<double>();
    SnapshotWriter::get_series(reader, snapshots_.get());
    AnalysisCheckpoint::expect_end(reader);
  });
}

}  // namespace slopelab::sph
