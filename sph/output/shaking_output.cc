#include "sph/output/shaking_output.h"

#include <string>
#include <vector>

#include "core/figures.h"
#include "core/output.h"
#include "core/section_json.h"

namespace slopelab::sph {

namespace fs = std::filesystem;

namespace {

std::string history_csv(const ShakingResult& result) {
  core::CsvTable table({"time_s", "table_acceleration_m_per_s2", "table_velocity_m_per_s", "table_displacement_m",
                        "kinetic_energy_j_per_m", "max_displacement_m", "crest_settlement_m",
                        "crest_horizontal_m", "toe_advance_m"});
  for (const ShakingHistoryRow& row : result.history)
    table.add_row(std::vector<double>{row.time, row.table_acceleration, row.table_velocity, row.table_displacement,
                                      row.kinetic_energy, row.max_displacement, row.crest_settlement,
                                      row.crest_horizontal, row.toe_advance});
  return table.str();
}

// One column per sensor, named after it (CsvTable quotes what needs it).
std::string sensors_csv(const ShakingResult& result) {
  std::vector<std::string> header{"time_s"};
  for (const ShakingSensorTrace& sensor : result.sensors) header.push_back(sensor.name + " " + sensor.direction + " (m)");
  core::CsvTable table(header);
  for (std::size_t k = 0; k < result.history.size(); ++k) {
    std::vector<double> row{result.history[k].time};
    for (const ShakingSensorTrace& sensor : result.sensors) row.push_back(sensor.displacement[k]);
    table.add_row(row);
  }
  return table.str();
}

std::string bands_csv(const ShakingResult& result) {
  core::CsvTable table({"interval", "start_s", "end_s", "particles", "reach_behind_crest_m", "lowest_elevation_m"});
  for (std::size_t k = 0; k < result.bands.size(); ++k) {
    const FailureBand& band = result.bands[k];
    table.add_row(std::vector<double>{static_cast<double>(k), band.start, band.end,
                                      static_cast<double>(band.particles), band.reach_behind_crest,
                                      band.lowest_elevation});
  }
  return table.str();
}

// Per soil particle in id order: its initial position and the plastic
// shear strain it gained in each failure interval.
std::string band_strain_csv(const ShakingResult& result) {
  std::vector<std::string> header{"x0_m", "y0_m"};
  for (std::size_t k = 0; k < result.bands.size(); ++k) header.push_back("interval_" + std::to_string(k));
  core::CsvTable table(header);
  for (std::size_t id = 0; id < result.initial_positions_by_id.size(); ++id) {
    std::vector<double> row{result.initial_positions_by_id[id][0], result.initial_positions_by_id[id][1]};
    for (const auto& strain : result.band_strain) row.push_back(strain[id]);
    table.add_row(row);
  }
  return table.str();
}

std::string particles_csv(const ShakingResult& result) {
  core::CsvTable table({"x0_m", "y0_m", "x_m", "y_m", "plastic_shear_strain", "material"});
  for (const auto& row : result.final_particles) table.add_row(std::vector<double>(row.begin(), row.end()));
  return table.str();
}

}  // namespace

nlohmann::json write_shaking_outputs(const core::Case& study_case, const ShakingResult& result, const fs::path& folder,
                                     bool quiet) {
  nlohmann::json summary = core::summary_header("seismic", study_case.path, study_case.title, study_case.input_json);
  summary["solver"] = "sph";
  summary["shaking_table"] = to_json(result);
  summary["section"] = core::section_json(study_case);
  core::write_file_atomically(folder / "history.csv", history_csv(result));
  core::write_file_atomically(folder / "sensors.csv", sensors_csv(result));
  core::write_file_atomically(folder / "failure_bands.csv", bands_csv(result));
  core::write_file_atomically(folder / "band_strain.csv", band_strain_csv(result));
  core::write_file_atomically(folder / "particles.csv", particles_csv(result));
  core::write_file_atomically(folder / "summary.json", summary.dump(2) + "\n");
  summary["figure_drawn"] = core::draw_figure("plot_shaking.py", folder, quiet) == core::FigureStatus::drawn;
  return summary;
}

}  // namespace slopelab::sph
