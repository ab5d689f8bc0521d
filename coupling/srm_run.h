#pragma once
// `slopelab srm` (and `compare`, `verify`): the FE or SPH strength reduction
// of a case with the command's water, its result files, and its slip line
// compared with the LEM's Bishop circle.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>

#include "core/case.h"
#include "coupling/pore_pressure_source.h"
#include "coupling/run_settings.h"
#include "lem/lem_analysis.h"

namespace slopelab::coupling {

// The case as the strength reduction starts it: srm.bracket when the case
// gives one; else [FOS / 1.2, 1.2 FOS] around the LEM FOS of the same
// section and water at `time` (Bishop, or the first method of [lem]:
// `lem_critical` when the caller has searched already, else a fresh
// search, kept for the slip-line comparison); else the declared default.
// srm.bracket_source says which. The
// FE lower end is a gravity loading from zero stress that must be stable,
// and every factor between it and the FOS costs strength increments: a
// bracket close to the FOS saves both (docs/fem-srm.md).
struct StartedSrm {
  core::Case study_case;                    // with srm.bracket and srm.bracket_source set
  std::optional<lem::CriticalSurface> lem;  // the surface of the fresh LEM search, when there was one
  // The LEM surface to compare the slip line with: `given`, else the one searched here (null: none).
  const lem::CriticalSurface* surface(const lem::CriticalSurface* given) const {
    return given ? given : lem ? &*lem : nullptr;
  }
};
StartedSrm with_starting_bracket(const core::Case& study_case, const core::PorePressureField& water,
                                 std::optional<double> time = std::nullopt,
                                 const lem::CriticalSurface* lem_critical = nullptr);

// Runs the FE strength reduction (fem/mechanics/strength_reduction.h) and writes
// summary.json, srm_trials.csv (after every trial: a killed search leaves
// it readable), slip_line.csv and the VTU fields into `folder`; returns the
// summary; the search starts from with_starting_bracket. The slip line is
// compared with `lem_critical` when given (a caller that has searched
// already, as `compare` has), else with the critical circle of a fresh LEM
// search when the case has [lem]. With
// run.checkpoint it writes folder/srm_checkpoint.bin after every trial;
// run.resume continues from it when it exists.
nlohmann::json run_fem_srm(const core::Case& study_case, const WaterField& water,
                           const std::filesystem::path& folder, const RunSettings& run,
                           const lem::CriticalSurface* lem_critical = nullptr);

// Runs the SPH strength reduction ([srm], [srm.sph], [sph];
// sph/analyses/strength_reduction.h) and writes summary.json, trials.csv,
// displacement_histories.csv, histories/trial_NN_F*.csv, slip_line.csv,
// failure_particles.csv, failure_field/ (HDF5 + XDMF of the failed trial
// with the smallest F) and, with run.figure, the figures of
// scripts/plot_sph_srm.py; the slip line is compared as for the FE. With
// run.checkpoint it writes folder/srm_checkpoint.bin after the gravity
// loading and after every round of trials. Returns the summary.
nlohmann::json run_sph_srm(const core::Case& study_case, const WaterField& water,
                           const std::filesystem::path& folder, const RunSettings& run,
                           const lem::CriticalSurface* lem_critical = nullptr);

}  // namespace slopelab::coupling
