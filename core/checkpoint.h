#pragma once
// Binary checkpoints of long runs (the SPH runout and footing, sph/analyses/checkpoint.h;
// the FE footing, fem/mechanics/strip_footing.h): "long SPH/FE runs checkpoint and
// can resume", reproducing the uninterrupted run. The
// format is the in-memory representation of doubles and integers (a
// checkpoint is for resuming on the same machine and build, not an
// exchange format), behind a magic line, a version, the data's length and
// its CRC-32; readers check all four and every length, so a truncated,
// foreign or altered file (a flipped byte anywhere) is an error, never a
// silently wrong state. Files are written atomically (core/output.h), so a
// run killed while writing one leaves the previous checkpoint intact.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace slopelab::core {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run stopped on purpose after its options' stop_after_checkpoints
// checkpoints (the tests' stand-in for a killed run).
class CheckpointInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CheckpointWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_standard_layout_v<T>);  // plain numbers, Eigen fixed-size vectors and matrices, PODs
    const char* bytes = reinterpret_cast<const char*>(&value);
    data_.append(bytes, sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& values) {
    static_assert(std::is_standard_layout_v<T>);  // plain numbers, Eigen fixed-size vectors and matrices, PODs
    put<std::uint64_t>(values.size());
    if (!values.empty())
      data_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void put_string(const std::string& text) {
    put<std::uint64_t>(text.size());
    data_.append(text);
  }
  const std::string& data() const { return data_; }

 private:
  std::string data_;
};

class CheckpointReader {
 public:
  explicit CheckpointReader(std::string data) : data_(std::move(data)) {}
  template <class T>
  T get() {
    static_assert(std::is_standard_layout_v<T>);  // plain numbers, Eigen fixed-size vectors and matrices, PODs
    need(sizeof(T));
    T value;
    std::memcpy(static_cast<void*>(&value), data_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  // A count of items to read that take at least `bytes_per_item` each: a
  // count the rest of the data cannot hold is refused before anything is
  // allocated for it.
  std::size_t get_count(std::size_t bytes_per_item) {
    const auto n = get<std::uint64_t>();
    if (n > (data_.size() - offset_) / bytes_per_item) throw CheckpointError("checkpoint truncated");
    return static_cast<std::size_t>(n);
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get_count(sizeof(T));
    std::vector<T> values(n);
    if (n) std::memcpy(static_cast<void*>(values.data()), data_.data() + offset_, n * sizeof(T));
    offset_ += n * sizeof(T);
    return values;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string text = data_.substr(offset_, n);
    offset_ += n;
    return text;
  }
  bool at_end() const { return offset_ == data_.size(); }
  // The bytes not read yet; the reader is then at its end.
  std::string take_rest() {
    std::string rest = data_.substr(offset_);
    offset_ = data_.size();
    return rest;
  }

 private:
  void need(std::size_t n) const {
    if (data_.size() - offset_ < n) throw CheckpointError("checkpoint truncated");
  }
  std::string data_;
  std::size_t offset_ = 0;
};

// A checkpoint file: a magic line naming its kind (`magic`, e.g.
// "slopelab SPH checkpoint\n"), a format version, the length of the data
// (8 bytes) and its CRC-32 (4 bytes), then the data.
struct CheckpointFormat {
  const char* magic;
  std::uint32_t version;
  const char* description;  // for messages: "slopelab SPH checkpoint"
};

// Writes `writer`'s data, behind the format's magic line and version, to
// `path` atomically.
void write_checkpoint_file(const std::filesystem::path& path, const CheckpointWriter& writer,
                           const CheckpointFormat& format);
// Reads a file written by write_checkpoint_file with `format`; throws
// CheckpointError (naming the path) when it is missing, foreign, of
// another version, shorter or longer than its recorded length, or when its
// data do not match their CRC-32 (an altered or damaged file).
CheckpointReader read_checkpoint_file(const std::filesystem::path& path, const CheckpointFormat& format);
// The same for a file's `content` already read; `path` names it in messages.
CheckpointReader read_checkpoint_bytes(std::string content, const std::filesystem::path& path,
                                       const CheckpointFormat& format);
// The part of rank `rank` of `n_ranks` in a checkpoint written by every
// MPI rank: `file` itself on one rank, else file with ".rank-K-of-N"
// before its extension.
std::filesystem::path checkpoint_part_path(const std::filesystem::path& file, unsigned rank, unsigned n_ranks);
// A checksum of a case's input (its TOML echoed as JSON, core::Case::
// input_json): a checkpoint is only resumed by the case that wrote it
// (FNV-1a, 64 bit).
std::uint64_t case_fingerprint(const std::string& input_json);
// The CRC-32 (IEEE 802.3, Boost.CRC's crc_32_type) of `data`.
std::uint32_t checkpoint_checksum(const std::string& data);

}  // namespace slopelab::core
