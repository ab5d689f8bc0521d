#pragma once
// The rainfall-triggered slope study (`slopelab study`, [study]): the
// product's main job, one stage after another on one case file:
//
//   1. seepage   — the FE seepage ([seepage], initial state from its
//                  `initial` key, e.g. a steady solve for the initial water
//                  table) under the [rainfall] hyetograph, transient; the
//                  stored fields become a time-dependent pore-pressure field;
//   2. stability — at each stability time the LEM critical FOS of every
//                  study method with those pore pressures, the search re-run
//                  and seeded with the previous critical circle;
//   3. failure   — the first time the FOS of the first method drops below
//                  study.target_fos (linear interpolation between times);
//   4. srm       — optional FE strength reduction at study.srm_times;
//   5. runout    — when the slope fails: the SPH runout from the state at the
//                  failure time (what the soil carries as pore pressure:
//                  study.runout_pore_pressure, docs/study.md).
//
// Every finished stage (and every stability time) is recorded in
// DIR/study_state.json, the seepage field in DIR/seepage/field.bin, so that
// `--resume` continues an interrupted study without redoing finished work.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/case.h"
#include "core/pore_pressure_field.h"
#include "core/point.h"
#include "fem/seepage/seepage_pore_pressure.h"
#include "lem/slice_geometry.h"
#include "sph/analyses/runout.h"

namespace slopelab::coupling {

// Raised for a study that cannot go on: a failed seepage, a resume of a
// folder that belongs to another case. The message says which and why.
class StudyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The folder holds another (or an edited) case's study, or its state cannot
// be read: nothing was run, and the folder is left as it was.
class StudyResumeRefused : public StudyError {
 public:
  using StudyError::StudyError;
};

struct StudyOptions {
  std::filesystem::path folder;  // results and stage state
  bool resume = false;           // continue from DIR/study_state.json
  // One line per stage event (start, end, each stability time).
  std::function<void(const std::string&)> log;
  // SPH progress (simulated time, steps/s) during the runout.
  std::function<void(const sph::RunoutProgress&)> runout_progress;
  // Tests (--inject-nan): a NaN in the seepage field stored at this output
  // index and in the runout's state at this step (core/non_finite_state.h).
  core::NanInjection nan_injection;
};

// With [lem.probabilistic]: one method's FOS statistics at one time.
struct ReliabilityBand {
  double probability_of_failure = 0.0;  // P(F < 1) over the samples
  double mean = 0.0, standard_deviation = 0.0;
  double percentile_5 = 0.0, percentile_95 = 0.0;
};

struct StabilityPoint {
  double time = 0.0;                 // s
  std::vector<double> fos;           // per study method; NaN: no admissible circle
  std::vector<ReliabilityBand> reliability;  // per study method; empty without [lem.probabilistic]
  std::vector<lem::Circle> circles;  // per method, case coordinates
  std::vector<core::Point> entries, exits;  // per method, on the ground
  long circles_evaluated = 0;
  double elapsed_s = 0.0;
};

struct SrmPoint {
  std::string solver = "fem";  // fem or sph
  double time = 0.0;  // s
  double fos = 0.0, stable_factor = 0.0, failing_factor = 0.0;
  std::size_t trials = 0;
  double elapsed_s = 0.0;
  std::string failure;  // non-empty: the analysis did not finish
};

struct StudyResult {
  std::vector<std::string> methods;
  nlohmann::json seepage;  // fem::to_json of the seepage stage
  std::vector<StabilityPoint> stability;
  double initial_fos = 0.0;   // first method at the first stability time
  double minimum_fos = 0.0;   // first method, over all stability times
  double minimum_fos_time = 0.0;
  std::optional<double> failure_time;  // s, FOS = target_fos crossed
  // With [lem.probabilistic]: when the first method's P(F < 1) first
  // exceeds study.probability_threshold; its largest value and when.
  std::optional<double> probability_threshold_time;  // s
  double maximum_probability_of_failure = 0.0;
  double maximum_probability_time = 0.0;  // s
  bool failed_at_start = false;        // FOS < target already at the first time
  std::vector<SrmPoint> srm;
  // "done", "resumed" (taken from an earlier run), "no failure", "disabled",
  // or "failed: why".
  std::string runout_status;
  nlohmann::json runout;                   // sph::to_json, when done
  std::optional<sph::RunoutResult> runout_result;  // when run now (for its files)
  std::vector<double> snapshot_times;      // s, of the pore-pressure snapshots
  nlohmann::json stage_seconds = nlohmann::json::object();  // wall time per stage
  std::vector<std::string> resumed_stages;
  std::vector<std::string> warnings;
};

// Runs (or resumes) the study of `study_case` ([study] present) into
// options.folder: seepage/ (VTU series, mass_balance.csv, summary.json,
// field.bin), stability.csv, pore_pressure_snapshots.csv, hyetograph.csv,
// study_state.json; write_study_outputs then writes the runout's files
// (from runout_result), the summary and the report. Throws core::CaseError for input errors, StudyError when a
// stage cannot be completed.
StudyResult run_rainfall_study(const core::Case& study_case, const StudyOptions& options);

// The `study` part of summary.json.
nlohmann::json to_json(const StudyResult& result);

// The study's own result files in `folder`, after run_rainfall_study: the
// runout's files in runout/ (when it ran now), summary.json (the case, the
// section and to_json(result)) and report.html with its figures
// (scripts/study_report.py). Returns the summary; `report_drawn` tells
// whether the report could be drawn (no Python/matplotlib: a warning).
struct StudySummary {
  nlohmann::json summary;
  bool report_drawn = false;
};
StudySummary write_study_outputs(const core::Case& study_case, const StudyResult& result,
                                 const std::filesystem::path& folder, bool quiet);

// The FOS crossing: the first time the series (times, fos) drops below
// `target`, linearly interpolated; none if it never does. NaN FOS values
// are skipped.
std::optional<double> crossing_time(const std::vector<double>& times,
                                    const std::vector<double>& fos, double target);

// u = pore_pressure at time t sampled on a regular grid over the section
// (nx × ny points, NaN above the ground): the table the report draws.
std::string pore_pressure_snapshots_csv(const core::Section& section,
                                        const core::PorePressureField& water,
                                        const std::vector<double>& times, int nx, int ny);

// The pore pressure a study's runout carries after failure. The seepage
// field lives on the undeformed section; once the soil slides it leaves that
// mesh, so the runout cannot keep sampling the seepage. The study's choice
// (study.runout_pore_pressure), with the runout's clock t = 0 at failure:
//
//   frozen   — u(p, t) = max(0, u_seepage(p, t_failure)) · exp(−t / t_d): the
//              pore pressure at the failure time, where the soil was,
//              decaying with the dissipation time t_d (none for t_d = 0). The
//              runout evaluates it at each particle's initial position (the
//              particle carries its pore water: undrained-like, an upper bound
//              on the mobility for t_d = 0);
//   evolving — u(p, t) = max(0, u_seepage(p, t_failure + t)) · exp(−t / t_d):
//              the same, but the water keeps following the seepage run (the
//              rain goes on); beyond the seepage run's end the last stored
//              field (the seepage field clamps its time);
//   dry      — none (drained, a lower bound): a null field.
//
// Suction is not carried: it is lost when the soil fails. Limits: no
// generation of excess pore pressure by shearing or compaction, no flow
// during the runout other than the stated decay.
std::shared_ptr<const core::PorePressureField> runout_pore_pressure(const core::PorePressureField& seepage,
                                                                    double failure_time,
                                                                    const core::StudySettings& study);

}  // namespace slopelab::coupling
