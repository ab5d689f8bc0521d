// Fuzzing harness: the checkpoint readers. The bytes are taken two ways.
// 1. As a whole file: core::read_checkpoint_bytes must accept it only with
//    the right magic, version, length and CRC-32, else throw
//    core::CheckpointError.
// 2. As the data behind the frame (after the magic line, version, length
//    and CRC when the bytes start with the SPH magic, else all of them),
//    decoded the way a resumed SPH runout and strength reduction decode
//    theirs — as if the checksum had matched: a file written by a faulty
//    build must still be refused with a CheckpointError, never read out of
//    bounds or allocate what the data cannot hold.
// The state is read into the solver of the tests' 50-particle column.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <fstream>
#include <sstream>
#include <string>

#include "core/case.h"
#include "sph/analyses/checkpoint.h"
#include "sph/analyses/gravity_loading.h"
#include "sph/analyses/runout.h"
#include "sph/analyses/slope_model.h"
#include "sph/analyses/srm_records.h"
#include "sph/numerics/solver.h"
#include "sph/output/snapshot_writer.h"

namespace {

using namespace slopelab;

// The small column of the tests (tests/cases/small-column.toml) at dx = 0.02.
std::string column_case() {
  std::ifstream in(std::string(SLOPELAB_SOURCE_DIR) + "/tests/cases/small-column.toml");
  std::stringstream text;
  text << in.rdbuf() << "[sph]\ndx = 0.02\nend_time = 1.0\n";
  return text.str();
}

sph::SphSolver<2>& column_solver() {
  static std::unique_ptr<sph::SphSolver<2>> solver = [] {
    const core::Case study_case = core::read_case_text(column_case(), "small-column.toml");
    sph::SlopeModel model = sph::build_slope_model(study_case);
    return std::make_unique<sph::SphSolver<2>>(std::move(model.soil), std::move(model.boundary), model.settings,
                                                sph::make_loading_models(study_case, 1.0));
  }();
  return *solver;
}

// The runout checkpoint's data: the head (fingerprint), the solver's state,
// the runout's own records and the snapshot series.
void decode_runout(const std::string& data) {
  core::CheckpointReader reader(data);
  reader.get<std::uint64_t>();
  column_solver().read_state(reader);
  reader.get<sph::GravityLoadingResult>();
  for (int k = 0; k < 2; ++k) reader.get<double>();
  reader.get<std::uint8_t>();
  for (int k = 0; k < 2; ++k) reader.get<double>();
  reader.get_vector<sph::RunoutHistoryRow>();
  sph::SnapshotWriter::get_series(reader, nullptr);
  sph::AnalysisCheckpoint::expect_end(reader);
}

// The strength reduction's records: particle sets and trials.
void decode_strength_reduction(const std::string& data) {
  core::CheckpointReader reader(data);
  sph::get_particles(reader);
  sph::get_particles(reader);
  for (int k = 0; k < 4 && !reader.at_end(); ++k) sph::get_trial(reader);
  sph::get_field(reader);
}

template <class Decode>
void expect_refusal_or_success(Decode&& decode, const std::string& data) {
  try {
    decode(data);
  } catch (const core::CheckpointError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  const std::string content(reinterpret_cast<const char*>(bytes), size);
  for (const auto& format : {sph::sph_checkpoint_format, sph::sph_srm_checkpoint_format}) {
    try {
      core::read_checkpoint_bytes(content, "fuzz.bin", format);
    } catch (const core::CheckpointError& error) {
      if (std::string(error.what()).find("fuzz.bin") == std::string::npos) std::abort();
    }
  }
  // Behind the frame: the magic as a string (8-byte length), the version
  // (4), the data's length (8) and CRC-32 (4).
  const std::string magic = sph::sph_checkpoint_format.magic;
  const std::size_t frame = 8 + magic.size() + 4 + 8 + 4;
  const bool framed = size >= frame && content.compare(8, magic.size(), magic) == 0;
  const std::string data = framed ? content.substr(frame) : content;
  expect_refusal_or_success(decode_runout, data);
  expect_refusal_or_success(decode_strength_reduction, data);
  return 0;
}
