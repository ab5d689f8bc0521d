#pragma once
// `slopelab seepage` and `[water] source = "seepage"` in one place: the case
// → a RichardsProblem (one soil-water model per material), the run (steady
// or transient), the stored fields as a PorePressureField and the VTU
// series. No deal.II types here, so app/ and coupling/ can use it.
#include "core/non_finite_state.h"
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/case.h"
#include "fem/mpi_session.h"
#include "fem/seepage/seepage_pore_pressure.h"
#include "fem/seepage/soil_water_model.h"
#include "fem/seepage/water_balance.h"

namespace slopelab::fem {

// The model class for a material's case-file parameters.
std::shared_ptr<const SoilWaterModel> make_soil_water_model(const core::SoilWaterParameters& parameters);

struct SeepageRunOptions {
  std::optional<std::filesystem::path> vtu_folder;  // none: no field files
  bool progress = false;                            // one line per output time on stdout
  // The distributed solver (fem/seepage/richards_distributed.h, p4est + Trilinos)
  // is used whenever the program runs on more than one MPI rank
  // (`mpirun -np N`); this asks for it on one rank too.
  bool distributed = false;
  // Tests (--inject-nan): the field stored at the output time of this index
  // gets a NaN (core/non_finite_state.h).
  core::NanInjection nan_injection;
};

struct SeepageAnalysisResult {
  bool steady = false;
  unsigned int n_cells = 0;
  unsigned int n_dofs = 0;
  int degree = 1;
  std::size_t n_steps = 0;
  std::size_t n_nonlinear_iterations = 0;
  double end_time = 0.0;  // s reached
  double elapsed_s = 0.0;
  std::vector<StepBalance> balance;
  std::vector<double> output_times;        // s
  std::vector<std::string> vtu_files;      // relative to the folder
  std::vector<double> boundary_inflow;     // m²/s per entry of [[seepage.boundaries]], final state
  double water_volume = 0.0;               // m² (per m width), final state
  double min_pressure_head = 0.0, max_pressure_head = 0.0;  // m, final state
  // Pressure head (m) at each [seepage] probe, one row per output time.
  std::vector<std::vector<double>> probe_pressure_heads;
  // Water-table height (m) at each seepage.water_table_x, one row per output
  // time (NaN where the vertical is unsaturated throughout).
  std::vector<std::vector<double>> water_table_heights;
  // Linear solves of the Picard iterations.
  std::string linear_solver;  // "direct" or "cg-amg" (the one used for this mesh)
  unsigned long n_cg_iterations = 0;
  unsigned long n_amg_builds = 0;
  int n_mpi_ranks = 1;  // ranks the mesh was distributed over (1: serial solver or one rank)
  bool distributed = false;  // solved by the distributed solver
  // The whole field on every rank (gathered from the ranks' cells when
  // distributed), so that LEM and SPH can query it anywhere.
  std::unique_ptr<SeepagePorePressure> field;
  // Set when the run stopped on non-convergence (the partial results above
  // are up to the last good step).
  std::optional<std::string> failure;
};

// Case-level checks (core::check_seepage_case) as a CaseError, then the run.
// Under MPI with several ranks every rank must call it (it is collective);
// each gets the same result.
SeepageAnalysisResult run_seepage_analysis(const core::Case& study_case, const SeepageRunOptions& options);

// The water-table height at abscissa x and `time`: the highest y on the
// vertical through x, between the base and the ground, where the pressure
// head is 0 (a perched water table above the main one counts: it is the
// first saturated point met from the ground down). Scanned down from the
// ground in steps of 1/1000 of the section height, then bisected to 1e-6 m
// on the interpolated field. NaN when the vertical is unsaturated throughout.
double water_table_height(const SeepagePorePressure& field, const core::Section& section, double x, double time);

nlohmann::json to_json(const SeepageAnalysisResult& result);
// One row per step: time, step, iterations, storage change, inflow, outflow,
// runoff, rainfall, cumulative relative error.
std::string mass_balance_csv(const SeepageAnalysisResult& result);
// One row per output time: time, then the pressure head at each probe.
std::string probes_csv(const SeepageAnalysisResult& result, const core::SeepageSettings& settings);

// The result files of a seepage run in `folder` (which must exist), each
// written atomically: mass_balance.csv, probes.csv (when the case has probes)
// and summary.json (summary header + to_json). Returns the summary, for
// callers that add to it and write it again. Under MPI only rank 0 writes
// (the others return the same summary).
nlohmann::json write_seepage_outputs(const core::Case& study_case, const SeepageAnalysisResult& result,
                                     const std::filesystem::path& folder);

}  // namespace slopelab::fem
