#pragma once
// `slopelab seismic --solver lem`: the yield acceleration of every [lem]
// method and, with [earthquake], Newmark's sliding-block displacement, with
// the case's water (lem/seismic_analysis.h). Writes summary.json,
// motion.csv, yield_trials.csv, newmark_<method>_<polarity>.csv and
// seismic.png into `folder`.
#include <nlohmann/json.hpp>

#include <filesystem>

#include "core/case.h"
#include "core/pore_pressure_field.h"
#include "coupling/run_settings.h"
#include "lem/seismic_analysis.h"
#include "sph/analyses/shaking_table.h"

namespace slopelab::coupling {

// No [lem] table: a core::CaseError naming `slopelab seismic`.
void require_seismic_tables(const core::Case& study_case);

struct SeismicRun {
  lem::SeismicAnalysisResult result;
  nlohmann::json summary;  // as written, plus "figure_drawn"
};

// With the case's water (coupling::make_water_field, built once by the
// caller). Bad input (no [lem], no admissible surface at some k) is a
// core::CaseError.
SeismicRun run_lem_seismic(const core::Case& study_case, const core::PorePressureField& water,
                           const std::filesystem::path& folder, bool quiet);

// `slopelab seismic --solver sph`: the section on a shaking table
// (sph/analyses/shaking_table.h) with snapshots into folder/snapshots,
// checkpoints with run.checkpoint (run.resume continues from the last one)
// and progress on a terminal with run.progress; then its files
// (sph/output/shaking_output.h). Dry: the shaking table's soil carries no
// pore water ([water] is refused by the caller).
struct ShakingRun {
  sph::ShakingResult result;
  nlohmann::json summary;  // as written, plus "figure_drawn"
};
ShakingRun run_sph_seismic(const core::Case& study_case, const std::filesystem::path& folder, const RunSettings& run);

}  // namespace slopelab::coupling
