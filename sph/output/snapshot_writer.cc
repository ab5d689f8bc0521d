#include "sph/output/snapshot_writer.h"

#include <hdf5.h>

#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/output.h"

namespace slopelab::sph {

namespace fs = std::filesystem;

namespace {

// Fields written per particle: name and number of components.
struct FieldLayout {
  const char* name;
  int components;
};
constexpr FieldLayout fields[] = {
    {"position", 3},  {"velocity", 3},  {"displacement", 3}, {"stress_xx", 1},
    {"stress_yy", 1}, {"stress_zz", 1}, {"stress_xy", 1},    {"mean_stress", 1},
    {"sqrt_j2", 1},   {"plastic_shear_strain", 1},           {"material", 1},
    {"id", 1},        {"pore_pressure", 1},
};

// Returns false when any HDF5 call fails.
bool write_dataset(hid_t file, const std::string& name, const std::vector<double>& values,
                   std::size_t n_rows, int components) {
  hsize_t dims[2] = {n_rows, static_cast<hsize_t>(components)};
  const hid_t space = H5Screate_simple(components == 1 ? 1 : 2, dims, nullptr);
  if (space < 0) return false;
  const hid_t dataset = H5Dcreate2(file, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT);
  bool written = dataset >= 0 && H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0;
  if (dataset >= 0) written = H5Dclose(dataset) >= 0 && written;
  return H5Sclose(space) >= 0 && written;
}

// The bytes of an HDF5 file holding `data` (one dataset per field), built in
// memory by HDF5's core driver: the library never touches the disk, so a
// full disk or an unwritable folder meets the project's own atomic write
// (one message naming the file, the earlier file intact) instead of HDF5's
// half-closed handles, which its exit handlers later crash on.
std::string hdf5_image(const std::vector<std::vector<double>>& data, std::size_t n, const std::string& name) {
  const auto failed = [&] { return std::runtime_error("cannot build the HDF5 snapshot " + name); };
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  if (access < 0 || H5Pset_fapl_core(access, 1 << 20, /*backing_store=*/0) < 0) throw failed();
  const hid_t file = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
  if (file < 0) throw failed();
  bool written = true;
  for (std::size_t f = 0; f < std::size(fields) && written; ++f)
    written = write_dataset(file, fields[f].name, data[f], n, fields[f].components);
  std::string image;
  if (written && H5Fflush(file, H5F_SCOPE_GLOBAL) >= 0) {
    const ssize_t size = H5Fget_file_image(file, nullptr, 0);
    if (size > 0) {
      image.resize(static_cast<std::size_t>(size));
      if (H5Fget_file_image(file, image.data(), image.size()) != size) image.clear();
    }
  }
  if (H5Fclose(file) < 0 || image.empty()) throw failed();
  return image;
}

}  // namespace

SnapshotWriter::SnapshotWriter(fs::path folder)
    : folder_(std::move(folder)), xdmf_path_(folder_ / "particles.xdmf") {
  fs::create_directories(folder_);
  // HDF5 failures are reported by the exceptions below, once, with the
  // file's name; not by the library's own error stack on the terminal.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

template <int dim>
fs::path SnapshotWriter::write(const Particles<dim>& particles, std::size_t n, double time) {
  std::ostringstream name;
  name << "particles_" << std::setw(5) << std::setfill('0') << entries_.size() << ".h5";
  const fs::path path = folder_ / name.str();

  std::vector<std::vector<double>> data(std::size(fields));
  for (std::size_t f = 0; f < std::size(fields); ++f) data[f].reserve(n * fields[f].components);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) {
      data[0].push_back(d < dim ? particles.position[i][d] : 0.0);
      data[1].push_back(d < dim ? particles.velocity[i][d] : 0.0);
      data[2].push_back(d < dim ? particles.position[i][d] - particles.initial_position[i][d] : 0.0);
    }
    const Tensor& sigma = particles.stress[i];
    data[3].push_back(sigma(0, 0));
    data[4].push_back(sigma(1, 1));
    data[5].push_back(sigma(2, 2));
    data[6].push_back(sigma(0, 1));
    data[7].push_back(sigma.trace() / 3.0);
    data[8].push_back(sqrt_j2(sigma));
    data[9].push_back(particles.plastic_shear_strain[i]);
    data[10].push_back(particles.material[i]);
    data[11].push_back(static_cast<double>(particles.id[i]));
    data[12].push_back(particles.pore_pressure[i]);
  }
  core::write_file_atomically(path, hdf5_image(data, n, name.str()));
  entries_.push_back({name.str(), time, n});
  write_xdmf();
  return path;
}

void SnapshotWriter::write_xdmf() const {
  std::ostringstream xml;
  xml << std::setprecision(10);
  xml << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry& entry : entries_) {
    xml << "   <Grid Name=\"t" << entry.time << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << entry.time << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << entry.n_particles
        << "\" NodesPerElement=\"1\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">\n"
        << "     <DataItem Dimensions=\"" << entry.n_particles << " 3\" NumberType=\"Float\" "
        << "Precision=\"8\" Format=\"HDF\">" << entry.file << ":/position</DataItem>\n"
        << "    </Geometry>\n";
    for (const FieldLayout& field : fields) {
      if (std::string(field.name) == "position") continue;
      xml << "    <Attribute Name=\"" << field.name << "\" AttributeType=\""
          << (field.components == 3 ? "Vector" : "Scalar") << "\" Center=\"Node\">\n"
          << "     <DataItem Dimensions=\"" << entry.n_particles
          << (field.components == 3 ? " 3" : "") << "\" NumberType=\"Float\" Precision=\"8\" "
          << "Format=\"HDF\">" << entry.file << ":/" << field.name << "</DataItem>\n"
          << "    </Attribute>\n";
    }
    xml << "   </Grid>\n";
  }
  xml << "  </Grid>\n </Domain>\n</Xdmf>\n";
  core::write_file_atomically(xdmf_path_, xml.str());
}

template fs::path SnapshotWriter::write<2>(const Particles<2>&, std::size_t, double);
template fs::path SnapshotWriter::write<3>(const Particles<3>&, std::size_t, double);

void SnapshotWriter::put_series(core::CheckpointWriter& writer, const SnapshotWriter* snapshots) {
  const std::vector<Entry> none;
  const std::vector<Entry>& entries = snapshots ? snapshots->entries_ : none;
  writer.put<std::uint64_t>(entries.size());
  for (const Entry& entry : entries) {
    writer.put_string(entry.file);
    writer.put(entry.time);
    writer.put<std::uint64_t>(entry.n_particles);
  }
}

void SnapshotWriter::get_series(core::CheckpointReader& reader, SnapshotWriter* snapshots) {
  // Each entry: a string's length, a time and a particle count.
  std::vector<Entry> entries(reader.get_count(3 * sizeof(std::uint64_t)));
  for (Entry& entry : entries) {
    entry.file = reader.get_string();
    entry.time = reader.get<double>();
    entry.n_particles = reader.get<std::uint64_t>();
  }
  if (snapshots) snapshots->restore(std::move(entries));
}

}  // namespace slopelab::sph
