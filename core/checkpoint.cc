#include "core/checkpoint.h"

#include <boost/crc.hpp>

#include <fstream>
#include <sstream>

#include "core/output.h"

namespace slopelab::core {

void write_checkpoint_file(const std::filesystem::path& path, const CheckpointWriter& writer,
                           const CheckpointFormat& format) {
  CheckpointWriter framed;
  framed.put_string(format.magic);
  framed.put<std::uint32_t>(format.version);
  framed.put<std::uint64_t>(writer.data().size());
  framed.put<std::uint32_t>(checkpoint_checksum(writer.data()));
  core::write_file_atomically(path, framed.data() + writer.data());
}

std::uint32_t checkpoint_checksum(const std::string& data) {
  boost::crc_32_type crc;
  crc.process_bytes(data.data(), data.size());
  return crc.checksum();
}

std::filesystem::path checkpoint_part_path(const std::filesystem::path& file, unsigned rank, unsigned n_ranks) {
  if (n_ranks <= 1) return file;
  std::filesystem::path part = file;
  part.replace_extension(".rank-" + std::to_string(rank) + "-of-" + std::to_string(n_ranks) +
                         file.extension().string());
  return part;
}

std::uint64_t case_fingerprint(const std::string& input_json) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : input_json) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

CheckpointReader read_checkpoint_file(const std::filesystem::path& path, const CheckpointFormat& format) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("cannot read the checkpoint " + path.string());
  std::ostringstream content;
  content << in.rdbuf();
  return read_checkpoint_bytes(content.str(), path, format);
}

CheckpointReader read_checkpoint_bytes(std::string content, const std::filesystem::path& path,
                                       const CheckpointFormat& format) {
  CheckpointReader header(std::move(content));
  std::uint64_t length = 0;
  std::uint32_t checksum = 0;
  try {
    if (header.get_string() != format.magic) throw CheckpointError("");
    const auto version = header.get<std::uint32_t>();
    if (version != format.version)
      throw CheckpointError(path.string() + " is a checkpoint of format version " +
                            std::to_string(version) + ", this build reads version " +
                            std::to_string(format.version));
    length = header.get<std::uint64_t>();
    checksum = header.get<std::uint32_t>();
  } catch (const CheckpointError& error) {
    if (std::string(error.what()).empty() || std::string(error.what()) == "checkpoint truncated")
      throw CheckpointError(path.string() + " is not a " + format.description);
    throw;
  }
  std::string data = header.take_rest();
  if (data.size() != length)
    throw CheckpointError(path.string() + " is damaged: " + std::to_string(data.size()) + " bytes of data where " +
                          std::to_string(length) + " were written" +
                          (data.size() < length ? " (truncated)" : ""));
  if (checkpoint_checksum(data) != checksum)
    throw CheckpointError(path.string() + " is damaged: its data do not match their CRC-32 (the file was altered "
                          "after it was written); delete it to start the run afresh");
  return CheckpointReader(std::move(data));
}

}  // namespace slopelab::core
