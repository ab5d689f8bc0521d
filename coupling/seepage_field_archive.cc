#include "coupling/seepage_field_archive.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "core/output.h"

namespace slopelab::coupling {

namespace {

constexpr char magic[] = "slopelab-field01";  // 16 characters + NUL
constexpr std::size_t magic_size = sizeof(magic) - 1;

template <typename T>
void put(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

class Reader {
 public:
  Reader(std::string bytes, std::filesystem::path path) : bytes_(std::move(bytes)), path_(std::move(path)) {}
  template <typename T>
  T get() {
    if (offset_ + sizeof(T) > bytes_.size())
      throw FieldArchiveError(path_.string() + ": truncated seepage field (" +
                              std::to_string(bytes_.size()) + " bytes)");
    T value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  std::size_t offset() const { return offset_; }
  std::size_t size() const { return bytes_.size(); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
  std::filesystem::path path_;
  std::size_t offset_ = 0;
};

}  // namespace

void save_seepage_field(const fem::SeepagePorePressure& field, const std::filesystem::path& path) {
  std::string bytes(magic, magic_size);
  const auto& cells = field.cells();
  put<std::int64_t>(bytes, field.degree());
  put<std::int64_t>(bytes, static_cast<std::int64_t>(cells.size()));
  put<std::int64_t>(bytes, static_cast<std::int64_t>(field.n_snapshots()));
  put<double>(bytes, field.water_unit_weight());
  for (const auto& corners : cells)
    for (const core::Point& corner : corners) {
      put<double>(bytes, corner.x);
      put<double>(bytes, corner.y);
    }
  for (std::size_t s = 0; s < field.n_snapshots(); ++s) {
    put<double>(bytes, field.snapshot_time(s));
    for (double head : field.snapshot_pressure_heads(s)) put<double>(bytes, head);
  }
  put<std::int64_t>(bytes, static_cast<std::int64_t>(bytes.size()));
  core::write_file_atomically(path, bytes);
}

std::unique_ptr<fem::SeepagePorePressure> load_seepage_field(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FieldArchiveError(path.string() + ": cannot open the saved seepage field");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  Reader reader(buffer.str(), path);
  if (reader.size() < magic_size || reader.bytes().compare(0, magic_size, magic) != 0)
    throw FieldArchiveError(path.string() + ": not a slopelab seepage field (bad magic)");
  for (std::size_t i = 0; i < magic_size; ++i) reader.get<char>();
  const auto degree = reader.get<std::int64_t>();
  const auto n_cells = reader.get<std::int64_t>();
  const auto n_snapshots = reader.get<std::int64_t>();
  const double water_unit_weight = reader.get<double>();
  if ((degree != 1 && degree != 2) || n_cells <= 0 || n_snapshots < 0)
    throw FieldArchiveError(path.string() + ": corrupt seepage field header");
  const std::size_t nodes_per_cell = static_cast<std::size_t>((degree + 1) * (degree + 1));
  const std::size_t expected = magic_size + 3 * 8 + 8 + static_cast<std::size_t>(n_cells) * 64 +
                               static_cast<std::size_t>(n_snapshots) *
                                   (8 + 8 * nodes_per_cell * static_cast<std::size_t>(n_cells)) +
                               8;
  if (reader.size() != expected)
    throw FieldArchiveError(path.string() + ": seepage field has " + std::to_string(reader.size()) +
                            " bytes, its header promises " + std::to_string(expected) +
                            " (truncated or corrupt)");
  std::vector<std::array<core::Point, 4>> cells(static_cast<std::size_t>(n_cells));
  for (auto& corners : cells)
    for (core::Point& corner : corners) {
      corner.x = reader.get<double>();
      corner.y = reader.get<double>();
    }
  auto field = std::make_unique<fem::SeepagePorePressure>(std::move(cells), static_cast<int>(degree),
                                                          water_unit_weight);
  for (std::int64_t s = 0; s < n_snapshots; ++s) {
    const double time = reader.get<double>();
    std::vector<double> heads(nodes_per_cell * static_cast<std::size_t>(n_cells));
    for (double& head : heads) head = reader.get<double>();
    field->add_snapshot(time, std::move(heads));
  }
  const std::size_t recorded = static_cast<std::size_t>(reader.get<std::int64_t>());
  if (recorded != reader.size() - 8)
    throw FieldArchiveError(path.string() + ": seepage field checksum mismatch (corrupt file)");
  return field;
}

}  // namespace slopelab::coupling
