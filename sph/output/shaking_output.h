#pragma once
// What `slopelab seismic --solver sph` keeps of a shaking-table run:
// summary.json, history.csv (the table's motion, kinetic energy, crest
// settlement and toe advance over time), sensors.csv (one column per
// sensor), failure_bands.csv (one row per failure interval), band_strain.csv
// (every particle's initial position and the plastic shear strain it gained
// in each interval), particles.csv (initial and final positions relative to
// the table, plastic shear strain) and shaking.png (scripts/plot_shaking.py).
#include <nlohmann/json.hpp>

#include <filesystem>

#include "core/case.h"
#include "sph/analyses/shaking_table.h"

namespace slopelab::sph {

// Writes the files above into `folder`; returns the summary (with
// "figure_drawn").
nlohmann::json write_shaking_outputs(const core::Case& study_case, const ShakingResult& result,
                                     const std::filesystem::path& folder, bool quiet);

}  // namespace slopelab::sph
