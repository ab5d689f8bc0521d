#include "coupling/rainfall_study.h"

#include "lem/probabilistic_lem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

#include "core/figures.h"
#include "core/output.h"
#include "core/section_json.h"
#include "coupling/runout_run.h"
#include "coupling/srm_run.h"
#include "coupling/seepage_field_archive.h"
#include "core/time_mapped_pore_pressure.h"
#include "core/required_tables.h"
#include "fem/seepage/seepage_analysis.h"
#include "fem/mechanics/strength_reduction.h"
#include "lem/lem_analysis.h"
#include "sph/analyses/strength_reduction.h"

namespace slopelab::coupling {

namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr int state_version = 1;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string format_time(double seconds) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << seconds / 3600.0 << " h";
  return out.str();
}

// The stage record of a study folder (study_state.json): which stages are
// done and their results, so that a resumed run picks up where it stopped.
// It is keyed to the case's content: resuming with an edited case is refused.
class StudyState {
 public:
  StudyState(fs::path folder, std::string case_key) : path_(folder / "study_state.json"), key_(std::move(case_key)) {
    state_ = {{"version", state_version}, {"case_key", key_}, {"stages", nlohmann::json::object()}};
  }

  void load_for_resume() {
    std::ifstream in(path_);
    if (!in) return;  // nothing to resume: start afresh
    nlohmann::json stored;
    try {
      in >> stored;
    } catch (const nlohmann::json::exception& error) {
      throw StudyResumeRefused(path_.string() + ": unreadable study state (" + error.what() +
                       "); delete it or run without --resume");
    }
    if (stored.value("version", 0) != state_version || stored.value("case_key", "") != key_)
      throw StudyResumeRefused(path_.string() +
                       ": this folder holds a study of a different (or edited) case file; run without "
                       "--resume to start again, or use another -o folder");
    state_ = std::move(stored);
  }

  bool done(const std::string& stage) const {
    return state_["stages"].contains(stage) && state_["stages"][stage].value("done", false);
  }
  nlohmann::json& stage(const std::string& name) {
    auto& stages = state_["stages"];
    if (!stages.contains(name)) stages[name] = {{"done", false}};
    return stages[name];
  }
  void save() const { core::write_file_atomically(path_, state_.dump(1) + "\n"); }

 private:
  fs::path path_;
  std::string key_;
  nlohmann::json state_;
};

nlohmann::json to_json(const StabilityPoint& point) {
  nlohmann::json circles = nlohmann::json::array();
  for (std::size_t m = 0; m < point.circles.size(); ++m)
    circles.push_back({{"x", point.circles[m].x}, {"y", point.circles[m].y}, {"r", point.circles[m].r},
                       {"entry", {point.entries[m].x, point.entries[m].y}},
                       {"exit", {point.exits[m].x, point.exits[m].y}}});
  auto number_or_null = [](double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); };
  nlohmann::json fos = nlohmann::json::array();
  for (double value : point.fos) fos.push_back(number_or_null(value));
  nlohmann::json json{{"time", point.time}, {"fos", fos}, {"circles", circles},
                      {"circles_evaluated", point.circles_evaluated}, {"elapsed_s", point.elapsed_s}};
  if (!point.reliability.empty()) {
    nlohmann::json bands = nlohmann::json::array();
    for (const ReliabilityBand& band : point.reliability)
      bands.push_back({{"probability_of_failure", number_or_null(band.probability_of_failure)},
                       {"mean_fos", number_or_null(band.mean)},
                       {"standard_deviation", number_or_null(band.standard_deviation)},
                       {"fos_percentile_5", number_or_null(band.percentile_5)},
                       {"fos_percentile_95", number_or_null(band.percentile_95)}});
    json["reliability"] = bands;
  }
  return json;
}

StabilityPoint stability_point_from_json(const nlohmann::json& json) {
  StabilityPoint point;
  point.time = json.at("time").get<double>();
  for (const auto& value : json.at("fos")) point.fos.push_back(value.is_number() ? value.get<double>() : nan);
  for (const auto& circle : json.at("circles")) {
    point.circles.push_back({circle.at("x").get<double>(), circle.at("y").get<double>(), circle.at("r").get<double>()});
    point.entries.push_back({circle.at("entry")[0].get<double>(), circle.at("entry")[1].get<double>()});
    point.exits.push_back({circle.at("exit")[0].get<double>(), circle.at("exit")[1].get<double>()});
  }
  point.circles_evaluated = json.value("circles_evaluated", 0L);
  point.elapsed_s = json.value("elapsed_s", 0.0);
  auto number = [](const nlohmann::json& value) { return value.is_number() ? value.get<double>() : nan; };
  if (json.contains("reliability"))
    for (const auto& band : json.at("reliability"))
      point.reliability.push_back({number(band.at("probability_of_failure")), number(band.at("mean_fos")),
                                   number(band.at("standard_deviation")), number(band.at("fos_percentile_5")),
                                   number(band.at("fos_percentile_95"))});
  return point;
}

nlohmann::json to_json(const SrmPoint& point) {
  return {{"solver", point.solver}, {"time", point.time}, {"fos", point.fos}, {"stable_factor", point.stable_factor},
          {"failing_factor", point.failing_factor}, {"trials", point.trials},
          {"elapsed_s", point.elapsed_s}, {"failure", point.failure}};
}

SrmPoint srm_point_from_json(const nlohmann::json& json) {
  SrmPoint point;
  point.solver = json.value("solver", "fem");
  point.time = json.at("time").get<double>();
  point.fos = json.at("fos").get<double>();
  point.stable_factor = json.at("stable_factor").get<double>();
  point.failing_factor = json.at("failing_factor").get<double>();
  point.trials = json.at("trials").get<std::size_t>();
  point.elapsed_s = json.at("elapsed_s").get<double>();
  point.failure = json.value("failure", "");
  return point;
}

// A study key for the state file: the case content (echoed input) hashed.
std::string case_key(const core::Case& study_case) {
  std::ostringstream out;
  out << std::hex << std::hash<std::string>{}(study_case.input_json);
  return out.str();
}

void log(const StudyOptions& options, const std::string& line) {
  if (options.log) options.log(line);
}

// Stage 1: transient seepage from the case's initial state; the field is
// saved for a resumed run.
std::unique_ptr<fem::SeepagePorePressure> seepage_stage(const core::Case& study_case,
                                                        const StudyOptions& options, StudyState& state,
                                                        StudyResult& result) {
  const fs::path folder = options.folder / "seepage";
  const fs::path field_file = folder / "field.bin";
  if (state.done("seepage") && fs::exists(field_file)) {
    result.seepage = state.stage("seepage")["summary"];
    result.stage_seconds["seepage"] = state.stage("seepage").value("elapsed_s", 0.0);
    result.resumed_stages.push_back("seepage");
    log(options, "seepage: resumed from " + field_file.string());
    return load_seepage_field(field_file);
  }
  log(options, "seepage: transient FE seepage to " + format_time(study_case.seepage->end_time) + " ...");
  const auto start = std::chrono::steady_clock::now();
  fem::SeepageRunOptions run_options;
  run_options.vtu_folder = folder;
  run_options.nan_injection = options.nan_injection;
  fem::SeepageAnalysisResult seepage = fem::run_seepage_analysis(study_case, run_options);
  const nlohmann::json summary = fem::write_seepage_outputs(study_case, seepage, folder);
  if (seepage.failure)
    throw StudyError("the seepage stage failed: " + *seepage.failure + " (partial results in " +
                     folder.string() + ")");
  save_seepage_field(*seepage.field, field_file);
  const double elapsed = seconds_since(start);
  result.seepage = summary["seepage"];
  result.stage_seconds["seepage"] = elapsed;
  auto& record = state.stage("seepage");
  record["summary"] = result.seepage;
  record["elapsed_s"] = elapsed;
  record["done"] = true;
  state.save();
  std::ostringstream line;
  line << "seepage: " << seepage.n_steps << " steps, " << seepage.n_dofs << " DOFs, "
       << std::setprecision(3) << elapsed << " s";
  log(options, line.str());
  return std::move(seepage.field);
}

std::vector<double> stability_times(const core::StudySettings& study,
                                    const fem::SeepagePorePressure& field) {
  if (!study.stability_times.empty()) return study.stability_times;
  std::vector<double> times;
  for (std::size_t s = 0; s < field.n_snapshots(); ++s) times.push_back(field.snapshot_time(s));
  return times;
}

StabilityPoint stability_at(const core::Case& lem_case, const core::PorePressureField& water, double time,
                            const std::vector<lem::Circle>& seeds) {
  StabilityPoint point;
  point.time = time;
  lem::LemAnalysisResult found;
  try {
    found = lem::run_lem_analysis(lem_case, water, time, seeds);
  } catch (const lem::NoAdmissibleCircle& error) {
    throw core::CaseError({error.what()});
  }
  for (const lem::CriticalSurface& critical : found.critical) {
    const bool ok = critical.fos > 0.0;
    point.fos.push_back(ok ? critical.fos : nan);
    // A non-circular surface has no circle to follow (nor to seed the next time with).
    point.circles.push_back(ok && critical.polyline.empty() ? critical.circle : lem::Circle{nan, nan, nan});
    point.entries.push_back(ok ? critical.entry : core::Point{nan, nan});
    point.exits.push_back(ok ? critical.exit : core::Point{nan, nan});
  }
  if (found.probabilistic)
    for (const lem::MethodReliability& method : found.probabilistic->methods) {
      const core::ReliabilitySummary& s = method.summary;
      point.reliability.push_back(
          {s.probability_of_failure, s.mean, s.standard_deviation, s.percentile_5, s.percentile_95});
    }
  point.circles_evaluated = found.circles_evaluated;
  point.elapsed_s = found.elapsed_s;
  return point;
}

// Stage 2: the critical FOS at every stability time; each time is recorded
// as it finishes.
void stability_stage(const core::Case& study_case, const core::PorePressureField& water,
                     const std::vector<double>& times, const StudyOptions& options, StudyState& state,
                     StudyResult& result) {
  core::Case lem_case = study_case;
  lem_case.lem->methods = result.methods;
  auto& record = state.stage("stability");
  if (!record.contains("points")) record["points"] = nlohmann::json::array();
  for (const auto& stored : record["points"]) result.stability.push_back(stability_point_from_json(stored));
  if (!result.stability.empty()) result.resumed_stages.push_back("stability");
  double elapsed = record.value("elapsed_s", 0.0);
  for (std::size_t i = result.stability.size(); i < times.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<lem::Circle> seeds;
    if (!result.stability.empty())
      for (const lem::Circle& circle : result.stability.back().circles)
        if (std::isfinite(circle.r)) seeds.push_back(circle);
    StabilityPoint point = stability_at(lem_case, water, times[i], seeds);
    elapsed += seconds_since(start);
    std::ostringstream line;
    line << "stability: t = " << format_time(point.time);
    for (std::size_t m = 0; m < result.methods.size(); ++m)
      line << ", " << result.methods[m] << " " << std::fixed << std::setprecision(3) << point.fos[m];
    log(options, line.str());
    record["points"].push_back(to_json(point));
    record["elapsed_s"] = elapsed;
    state.save();
    result.stability.push_back(std::move(point));
  }
  record["done"] = true;
  state.save();
  result.stage_seconds["stability"] = elapsed;
}

// Stage 3: when the first method's FOS crosses the target.
void find_failure(const core::StudySettings& study, StudyResult& result) {
  std::vector<double> times, fos;
  for (const StabilityPoint& point : result.stability) {
    times.push_back(point.time);
    fos.push_back(point.fos.front());
  }
  result.initial_fos = fos.empty() ? nan : fos.front();
  result.minimum_fos = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < fos.size(); ++i)
    if (std::isfinite(fos[i]) && fos[i] < result.minimum_fos) {
      result.minimum_fos = fos[i];
      result.minimum_fos_time = times[i];
    }
  result.failure_time = crossing_time(times, fos, study.target_fos);
  result.failed_at_start = !fos.empty() && std::isfinite(fos.front()) && fos.front() < study.target_fos;
  // P_f rising above the threshold is −P_f dropping below −threshold.
  std::vector<double> negative_probability;
  for (const StabilityPoint& point : result.stability) {
    if (point.reliability.empty()) break;
    const double probability = point.reliability.front().probability_of_failure;
    negative_probability.push_back(-probability);
    if (probability > result.maximum_probability_of_failure) {
      result.maximum_probability_of_failure = probability;
      result.maximum_probability_time = point.time;
    }
  }
  if (negative_probability.size() == times.size() && !times.empty()) {
    if (-negative_probability.front() > study.probability_threshold)
      result.probability_threshold_time = times.front();
    else
      result.probability_threshold_time = crossing_time(times, negative_probability, -study.probability_threshold);
  }
  if (result.failed_at_start)
    result.warnings.push_back("the slope is below the target FOS already at the first stability time (" +
                              std::to_string(fos.front()) + " < " + std::to_string(study.target_fos) +
                              "): it fails before the rain matters");
}

// One strength reduction of the study at `time` with the seepage pore
// pressures: FE ([srm.fem]) or SPH ([srm.sph], the field frozen at `time`).
// The numbers a study keeps of an FE or SPH strength reduction (both
// result types name them alike).
template <typename SrmResult>
void keep_srm_result(const SrmResult& srm, SrmPoint& point) {
  point.fos = srm.fos;
  point.stable_factor = srm.stable_factor;
  point.failing_factor = srm.failing_factor;
  point.trials = srm.trials.size();
}

SrmPoint strength_reduction_at(const core::Case& study_case, const fem::SeepagePorePressure& water,
                               const std::string& solver, double time) {
  SrmPoint point;
  point.solver = solver;
  point.time = time;
  try {
    // The bracket around the LEM FOS at this time when the case gives none.
    core::Case started = with_starting_bracket(study_case, water, time).study_case;
    if (solver == "sph") {
      started.srm->sph.water_time = time;
      // Not owned: the field outlives the analysis (it is the caller's).
      const std::shared_ptr<const core::PorePressureField> field(&water, [](const core::PorePressureField*) {});
      keep_srm_result(sph::run_strength_reduction(started, field), point);
    } else {
      fem::SrmOptions srm_options;
      srm_options.time = time;
      keep_srm_result(fem::run_strength_reduction(started, water, srm_options), point);
    }
  } catch (const fem::StrengthReductionFailure& error) {
    point.failure = error.what();
  } catch (const sph::StrengthReductionFailure& error) {
    point.failure = error.what();
  }
  return point;
}

// Stage 4: FE and/or SPH strength reduction at the chosen times.
void srm_stage(const core::Case& study_case, const fem::SeepagePorePressure& water,
               const StudyOptions& options, StudyState& state, StudyResult& result) {
  const core::StudySettings& study = *study_case.study;
  if (study.srm_times.empty()) return;
  auto& record = state.stage("srm");
  if (!record.contains("points")) record["points"] = nlohmann::json::array();
  for (const auto& stored : record["points"]) result.srm.push_back(srm_point_from_json(stored));
  if (!result.srm.empty()) result.resumed_stages.push_back("srm");
  double elapsed = record.value("elapsed_s", 0.0);
  // Every (solver, time) pair, solver by solver; a resumed study skips the
  // pairs it has.
  for (const std::string& solver : study.srm_solvers) {
    for (const double time : study.srm_times) {
      const bool done = std::any_of(result.srm.begin(), result.srm.end(), [&](const SrmPoint& point) {
        return point.solver == solver && point.time == time;
      });
      if (done) continue;
      log(options, "srm: " + std::string(solver == "sph" ? "SPH" : "FE") + " strength reduction at t = " +
                       format_time(time) + " ...");
      const auto start = std::chrono::steady_clock::now();
      SrmPoint point = strength_reduction_at(study_case, water, solver, time);
      point.elapsed_s = seconds_since(start);
      elapsed += point.elapsed_s;
      std::ostringstream line;
      line << "srm: " << solver << " t = " << format_time(point.time) << ", FOS "
           << (point.failure.empty() ? std::to_string(point.fos) : "not found: " + point.failure);
      log(options, line.str());
      record["points"].push_back(to_json(point));
      record["elapsed_s"] = elapsed;
      state.save();
      result.srm.push_back(point);
    }
  }
  record["done"] = true;
  state.save();
  result.stage_seconds["srm"] = elapsed;
}

// Stage 5: the SPH runout from the state at the failure time.
void runout_stage(const core::Case& study_case, const fem::SeepagePorePressure& field,
                  const StudyOptions& options, StudyState& state, StudyResult& result) {
  const core::StudySettings& study = *study_case.study;
  if (!study.runout) {
    result.runout_status = "disabled";
    return;
  }
  if (!result.failure_time) {
    result.runout_status = "no failure";
    return;
  }
  if (state.done("runout")) {
    result.runout = state.stage("runout")["summary"];
    result.runout_status = "resumed";
    result.stage_seconds["runout"] = state.stage("runout").value("elapsed_s", 0.0);
    result.resumed_stages.push_back("runout");
    return;
  }
  log(options, "runout: SPH from the state at t = " + format_time(*result.failure_time) + " ...");
  const auto start = std::chrono::steady_clock::now();
  sph::RunoutOptions run_options;
  run_options.progress = options.runout_progress;
  run_options.snapshot_folder = options.folder / "runout" / "snapshots";
  // SPH checkpoints (sph.checkpoint_interval): a resumed study continues an
  // interrupted runout from its last one.
  run_options.checkpoint_file = options.folder / "runout" / "checkpoint.bin";
  run_options.resume = options.resume;
  run_options.pore_pressure = runout_pore_pressure(field, *result.failure_time, study);
  run_options.pore_pressure_carried = run_options.pore_pressure != nullptr;
  run_options.nan_injection = options.nan_injection;
  try {
    result.runout_result = sph::run_runout(study_case, run_options);
  } catch (const core::CaseError&) {
    throw;
  } catch (const core::NonFiniteState&) {
    throw;  // a fault, not a runout that did not finish: the study stops (exit 1)
  } catch (const std::exception& error) {
    result.runout_status = std::string("failed: ") + error.what();
    result.warnings.push_back("the SPH runout did not finish: " + std::string(error.what()));
    log(options, "runout: " + result.runout_status);
    return;
  }
  const double elapsed = seconds_since(start);
  result.runout = sph::to_json(*result.runout_result);
  result.runout_status = "done";
  result.stage_seconds["runout"] = elapsed;
  auto& record = state.stage("runout");
  record["summary"] = result.runout;
  record["elapsed_s"] = elapsed;
  record["done"] = true;
  state.save();
  std::ostringstream line;
  line << "runout: " << std::setprecision(3) << result.runout_result->runout_distance
       << " m toe advance, travel time " << result.runout_result->travel_time << " s, " << elapsed
       << " s";
  log(options, line.str());
}

std::string stability_csv(const StudyResult& result) {
  std::vector<std::string> header{"time_s", "time_h"};
  for (const std::string& method : result.methods)
    for (const char* column : {"fos_", "centre_x_", "centre_y_", "radius_", "entry_x_", "exit_x_"})
      header.push_back(column + method);
  const bool probabilistic = !result.stability.empty() && !result.stability.front().reliability.empty();
  if (probabilistic)
    for (const std::string& method : result.methods)
      for (const char* column : {"probability_of_failure_", "mean_fos_", "fos_standard_deviation_", "fos_p5_", "fos_p95_"})
        header.push_back(column + method);
  core::CsvTable table(header);
  for (const StabilityPoint& point : result.stability) {
    std::vector<double> row{point.time, point.time / 3600.0};
    for (std::size_t m = 0; m < result.methods.size(); ++m) {
      row.insert(row.end(), {point.fos[m], point.circles[m].x, point.circles[m].y, point.circles[m].r,
                             point.entries[m].x, point.exits[m].x});
    }
    if (probabilistic)
      for (std::size_t m = 0; m < result.methods.size(); ++m) {
        const ReliabilityBand band = m < point.reliability.size() ? point.reliability[m] : ReliabilityBand{nan, nan, nan, nan, nan};
        row.insert(row.end(), {band.probability_of_failure, band.mean, band.standard_deviation, band.percentile_5,
                               band.percentile_95});
      }
    table.add_row(row);
  }
  return table.str();
}

// The hyetograph at 1000 times over the seepage run (the report draws it
// with the water budget of seepage/mass_balance.csv).
std::string hyetograph_csv(const core::RainfallSettings& rainfall, double end_time) {
  core::CsvTable table({"time_s", "time_h", "intensity_mm_per_h"});
  constexpr double mm_per_hour = 1e-3 / 3600.0;
  constexpr int samples = 1000;
  for (int i = 0; i <= samples; ++i) {
    const double time = end_time * i / samples;
    table.add_row(std::vector<double>{time, time / 3600.0, rainfall.intensity_at(time) / mm_per_hour});
  }
  return table.str();
}

}  // namespace

std::optional<double> crossing_time(const std::vector<double>& times, const std::vector<double>& fos,
                                    double target) {
  double previous_time = nan, previous_fos = nan;
  for (std::size_t i = 0; i < times.size() && i < fos.size(); ++i) {
    if (!std::isfinite(fos[i])) continue;
    if (fos[i] < target) {
      if (!std::isfinite(previous_fos)) return times[i];
      // Linear between the last time above the target and this one.
      const double weight = (previous_fos - target) / (previous_fos - fos[i]);
      return previous_time + weight * (times[i] - previous_time);
    }
    previous_time = times[i];
    previous_fos = fos[i];
  }
  return std::nullopt;
}

std::string pore_pressure_snapshots_csv(const core::Section& section, const core::PorePressureField& water,
                                        const std::vector<double>& times, int nx, int ny) {
  std::vector<std::string> header{"x_m", "y_m"};
  for (double time : times) {
    std::ostringstream name;
    name << "u_kpa_t" << std::setprecision(10) << time;
    header.push_back(name.str());
  }
  core::CsvTable table(header);
  double y_top = section.base();
  for (const core::Point& vertex : section.surface().vertices()) y_top = std::max(y_top, vertex.y);
  for (int j = 0; j < ny; ++j) {
    const double y = section.base() + (y_top - section.base()) * j / (ny - 1);
    for (int i = 0; i < nx; ++i) {
      const double x = section.x_min() + (section.x_max() - section.x_min()) * i / (nx - 1);
      std::vector<double> row{x, y};
      const bool in_soil = y <= section.surface_elevation(x) + 1e-9;
      for (double time : times) row.push_back(in_soil ? water.pore_pressure({x, y}, time) / 1e3 : nan);
      table.add_row(row);
    }
  }
  return table.str();
}

std::shared_ptr<const core::PorePressureField> runout_pore_pressure(const core::PorePressureField& seepage,
                                                                    double failure_time,
                                                                    const core::StudySettings& study) {
  if (study.runout_water == core::StudySettings::RunoutWater::dry) return nullptr;
  core::TimeMap map;
  map.origin = failure_time;
  map.follows_time = study.runout_water == core::StudySettings::RunoutWater::evolving;
  map.keep_suction = false;  // suction is lost when the soil fails
  map.dissipation_time = study.dissipation_time;
  // Not owned: the seepage field outlives the runout (it is the caller's).
  const std::shared_ptr<const core::PorePressureField> borrowed(&seepage, [](const core::PorePressureField*) {});
  return std::make_shared<core::TimeMappedPorePressure>(borrowed, map);
}

StudyResult run_rainfall_study(const core::Case& study_case, const StudyOptions& options) {
  if (!study_case.study || !study_case.seepage || !study_case.rainfall || !study_case.lem)
    throw core::missing_table(study_case.path, "study", "`slopelab study`",
                              "[study] with [seepage], [rainfall] and [lem], see docs/case-file.md");
  const core::StudySettings& study = *study_case.study;
  StudyState state(options.folder, case_key(study_case));
  if (options.resume) state.load_for_resume();
  StudyResult result;
  result.methods = study.methods.empty() ? study_case.lem->methods : study.methods;

  const auto field = seepage_stage(study_case, options, state, result);
  stability_stage(study_case, *field, stability_times(study, *field), options, state, result);
  find_failure(study, result);
  if (result.failure_time)
    log(options, "failure: FOS (" + result.methods.front() + ") < " + std::to_string(study.target_fos) +
                     " at t = " + format_time(*result.failure_time));
  else
    log(options, "failure: none (lowest FOS " + std::to_string(result.minimum_fos) + ")");
  if (!result.stability.empty() && !result.stability.front().reliability.empty())
    log(options, "probability of failure (" + result.methods.front() + "): largest " +
                     std::to_string(result.maximum_probability_of_failure) + " at t = " +
                     format_time(result.maximum_probability_time) +
                     (result.probability_threshold_time
                          ? "; above " + std::to_string(study.probability_threshold) + " from t = " +
                                format_time(*result.probability_threshold_time)
                          : "; never above " + std::to_string(study.probability_threshold)));
  srm_stage(study_case, *field, options, state, result);
  runout_stage(study_case, *field, options, state, result);

  // What the report draws: the FOS series, the rain and the water budget,
  // the pore pressures at the snapshot times.
  result.snapshot_times = study.snapshot_times;
  if (result.snapshot_times.empty()) {
    result.snapshot_times.push_back(0.0);
    if (result.failure_time && *result.failure_time > 0.0) result.snapshot_times.push_back(*result.failure_time);
    if (study_case.seepage->end_time > result.snapshot_times.back())
      result.snapshot_times.push_back(study_case.seepage->end_time);
  }
  core::write_file_atomically(options.folder / "stability.csv", stability_csv(result));
  core::write_file_atomically(options.folder / "hyetograph.csv",
                              hyetograph_csv(*study_case.rainfall, study_case.seepage->end_time));
  core::write_file_atomically(options.folder / "pore_pressure_snapshots.csv",
                              pore_pressure_snapshots_csv(study_case.section, *field,
                                                          result.snapshot_times, 161, 81));
  return result;
}

nlohmann::json to_json(const StudyResult& result) {
  nlohmann::json json;
  json["methods"] = result.methods;
  nlohmann::json stability = nlohmann::json::array();
  for (const StabilityPoint& point : result.stability) stability.push_back(to_json(point));
  json["stability"] = stability;
  auto number_or_null = [](double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); };
  json["initial_fos"] = number_or_null(result.initial_fos);
  json["minimum_fos"] = number_or_null(result.minimum_fos);
  json["minimum_fos_time"] = result.minimum_fos_time;
  json["failure_time"] = result.failure_time ? nlohmann::json(*result.failure_time) : nlohmann::json();
  json["failed_at_start"] = result.failed_at_start;
  if (!result.stability.empty() && !result.stability.front().reliability.empty()) {
    json["probability_threshold_time"] =
        result.probability_threshold_time ? nlohmann::json(*result.probability_threshold_time) : nlohmann::json();
    json["maximum_probability_of_failure"] = result.maximum_probability_of_failure;
    json["maximum_probability_time"] = result.maximum_probability_time;
  }
  nlohmann::json srm = nlohmann::json::array();
  for (const SrmPoint& point : result.srm) srm.push_back(to_json(point));
  json["srm"] = srm;
  json["runout_status"] = result.runout_status;
  json["runout"] = result.runout;
  json["snapshot_times"] = result.snapshot_times;
  json["seepage"] = result.seepage;
  json["stage_seconds"] = result.stage_seconds;
  json["resumed_stages"] = result.resumed_stages;
  json["warnings"] = result.warnings;
  return json;
}

StudySummary write_study_outputs(const core::Case& study_case, const StudyResult& result,
                                 const std::filesystem::path& folder, bool quiet) {
  if (result.runout_result) write_runout_outputs(study_case, *result.runout_result, folder / "runout", true);
  StudySummary written;
  written.summary = core::summary_header("study", study_case.path, study_case.title, study_case.input_json);
  written.summary["study"] = to_json(result);
  written.summary["section"] = core::section_json(study_case);
  core::write_file_atomically(folder / "summary.json", written.summary.dump(2) + "\n");
  written.report_drawn = core::draw_figure("study_report.py", folder, quiet) == core::FigureStatus::drawn;
  return written;
}

}  // namespace slopelab::coupling
