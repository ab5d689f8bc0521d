#pragma once
// SPH checkpoints (the runout, sph/analyses/runout.h; the shaking table, sph/analyses/shaking_table.h; the footing, sph/analyses/strip_footing.h;
// the strength reduction, sph/analyses/strength_reduction.h) in the binary format of
// core/checkpoint.h, and what the three analyses do with their checkpoint
// files in one way (AnalysisCheckpoint; the step loop of the runout and the
// shaking table around it: sph/analyses/phase_loop.h).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/checkpoint.h"

namespace slopelab::sph {

using core::case_fingerprint;
using core::CheckpointError;
using core::CheckpointReader;
using core::CheckpointWriter;

// A runout's, a shaking table's or a footing's checkpoint.
inline constexpr core::CheckpointFormat sph_checkpoint_format{"slopelab SPH checkpoint\n", 3,
                                                              "slopelab SPH checkpoint"};
// A strength reduction's (each MPI rank its part, core::checkpoint_part_path).
inline constexpr core::CheckpointFormat sph_srm_checkpoint_format{"slopelab SPH strength reduction checkpoint\n", 2,
                                                                  "slopelab SPH strength reduction checkpoint"};

// Which analysis a checkpoint file belongs to, beyond its format.
struct CheckpointIdentity {
  core::CheckpointFormat format = sph_checkpoint_format;
  // Written first when non-empty, so that another analysis's checkpoint
  // of the same format and case is refused ("sph-footing": not a runout's).
  std::string kind;
  std::string kind_name;  // for the refusal: "an SPH footing"
  // The tables the case fingerprint stands for, for the refusal: "[sph] / [srm]".
  std::string settings;
};

// The checkpoint file of one analysis run: the case fingerprint (and the
// kind) at its head, so that a checkpoint is only resumed by the case and
// analysis that wrote it; "cannot resume from FILE: …" around every
// reading error; and the stop after stop_after checkpoints (> 0) with
// core::CheckpointInterrupted, the tests' stand-in for a killed run.
class AnalysisCheckpoint {
 public:
  // `file` empty: no checkpoints (write does nothing). `input_json`: the
  // case's input (core::Case::input_json), whose checksum is the fingerprint.
  AnalysisCheckpoint(std::filesystem::path file, CheckpointIdentity identity, const std::string& input_json,
                     int stop_after);

  bool enabled() const { return !file_.empty(); }
  // Whether there is a checkpoint to resume from.
  bool exists() const { return enabled() && std::filesystem::exists(file_); }
  const std::filesystem::path& file() const { return file_; }
  int written() const { return written_; }  // by this run

  // Writes the head, then `body`'s data, atomically; throws
  // core::CheckpointInterrupted("stopped after checkpoint N" + where())
  // when this was the stop_after-th.
  void write(const std::function<void(CheckpointWriter&)>& body, const std::function<std::string()>& where);
  // The file read and its head checked; the reader stands after the head.
  CheckpointReader open() const;
  // Runs `read` (which reads the rest) with its CheckpointErrors named
  // "cannot resume from FILE: …".
  template <class Read>
  void read(Read&& read) const {
    try {
      read();
    } catch (const CheckpointError& error) {
      throw CheckpointError("cannot resume from " + file_.string() + ": " + error.what());
    }
  }
  // A checkpoint read to its end holds nothing more.
  static void expect_end(const CheckpointReader& reader) {
    if (!reader.at_end()) throw CheckpointError("trailing data");
  }

 private:
  std::filesystem::path file_;
  CheckpointIdentity identity_;
  std::uint64_t fingerprint_ = 0;
  int stop_after_ = 0;
  int written_ = 0;
};

}  // namespace slopelab::sph
