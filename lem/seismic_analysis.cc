#include "lem/seismic_analysis.h"

#include <algorithm>
#include <chrono>

#include "core/units.h"

namespace slopelab::lem {

namespace {

std::vector<PolarityDisplacement> newmark_for(const core::GroundMotion& motion, double sliding_direction,
                                              double yield_acceleration, const std::string& polarity) {
  std::vector<double> driving(motion.horizontal.size());
  // The inertial force on the mass is −m a_base: it points down the slope
  // when the base accelerates against the sliding direction.
  for (std::size_t i = 0; i < driving.size(); ++i) driving[i] = -sliding_direction * motion.horizontal[i];
  std::vector<PolarityDisplacement> results;
  if (polarity != "reversed") results.push_back({"as-recorded", newmark_sliding_block(motion.time, driving, yield_acceleration)});
  if (polarity != "as-recorded") {
    for (double& a : driving) a = -a;
    results.push_back({"reversed", newmark_sliding_block(motion.time, driving, yield_acceleration)});
  }
  return results;
}

nlohmann::json episodes_json(const NewmarkResult& block) {
  nlohmann::json episodes = nlohmann::json::array();
  for (const SlidingEpisode& episode : block.episodes)
    episodes.push_back({{"start_s", episode.start}, {"end_s", episode.end}, {"displacement_m", episode.displacement}});
  return episodes;
}

}  // namespace

SeismicAnalysisResult run_seismic_analysis(const core::Case& c, const core::PorePressureField& water) {
  const auto start = std::chrono::steady_clock::now();
  const core::SeismicSettings settings = c.seismic.value_or(core::SeismicSettings{});
  if (!c.lem && !settings.yield_coefficient) throw std::invalid_argument(c.path + ": no [lem] table");
  SeismicAnalysisResult result;
  result.sliding_direction = c.section.faces_left() ? -1.0 : 1.0;
  std::vector<YieldAcceleration> yields;
  if (settings.yield_coefficient) {
    YieldAcceleration given;
    given.method = "given";
    given.status = YieldAcceleration::Status::given;
    given.coefficient = *settings.yield_coefficient;
    yields.push_back(given);
  } else {
    yields = find_yield_accelerations(c, water, settings.yield_tolerance, settings.max_coefficient);
  }
  if (c.earthquake) result.table = core::integrate_table_motion(c.earthquake->motion.time, c.earthquake->motion.horizontal);
  for (const YieldAcceleration& yield : yields) {
    MethodSeismicResult method;
    method.yield = yield;
    if (c.earthquake && yield.status != YieldAcceleration::Status::fails_statically) {
      const core::GroundMotion& motion = c.earthquake->motion;
      method.newmark = newmark_for(motion, result.sliding_direction, yield.coefficient * core::standard_gravity,
                                   settings.polarity);
      for (const PolarityDisplacement& displacement : method.newmark)
        method.governing_displacement = std::max(method.governing_displacement, displacement.block.permanent_displacement);
      const double peak = motion.peak_horizontal() / core::standard_gravity;
      if (peak > 0.0) method.jibson = jibson_2007_displacement(yield.coefficient / peak);
    }
    result.methods.push_back(std::move(method));
  }
  result.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

nlohmann::json to_json(const SeismicAnalysisResult& result, const core::Case& c) {
  nlohmann::json seismic;
  seismic["sliding_direction"] = result.sliding_direction > 0.0 ? "+x" : "-x";
  seismic["elapsed_s"] = result.elapsed_s;
  const core::SeismicSettings settings = c.seismic.value_or(core::SeismicSettings{});
  seismic["yield_tolerance"] = settings.yield_tolerance;
  seismic["max_coefficient"] = settings.max_coefficient;
  if (c.earthquake && result.table) {
    const core::GroundMotion& motion = c.earthquake->motion;
    const core::TableMotion& table = *result.table;
    seismic["earthquake"] = {
        {"description", motion.description},
        {"samples", motion.size()},
        {"duration_s", motion.duration()},
        {"peak_horizontal_acceleration_g", motion.peak_horizontal() / core::standard_gravity},
        {"peak_table_velocity_m_s", core::peak_magnitude(table.velocity)},
        {"peak_table_displacement_m", core::peak_magnitude(table.displacement)},
        {"final_table_velocity_m_s", table.velocity.back()},
        {"final_table_displacement_m", table.displacement.back()},
        {"baseline_correction", motion.baseline_correction},
        {"integration", core::motion_integration_method},
        {"vertical_component", motion.has_vertical() ? "read, not used by the rigid block (horizontal k only)" : "none"},
        {"polarity", settings.polarity},
    };
  }
  nlohmann::json methods = nlohmann::json::array();
  for (const MethodSeismicResult& method : result.methods) {
    const YieldAcceleration& yield = method.yield;
    nlohmann::json entry{{"method", yield.method},
                         {"status", status_name(yield.status)},
                         {"yield_coefficient", yield.coefficient},
                         {"searches", yield.trials.size()}};
    if (yield.status != YieldAcceleration::Status::given) entry["static_fos"] = yield.static_fos;
    entry["warnings"] = yield.warnings;
    nlohmann::json trials = nlohmann::json::array();
    for (const YieldTrial& trial : yield.trials) trials.push_back({trial.coefficient, trial.fos});
    entry["trials_k_fos"] = trials;
    if (yield.surface.fos > 0.0) {
      entry["surface_near_yield"] = surface_json(yield.surface);
      entry["surface_near_yield"]["coefficient"] = yield.surface_coefficient;
    }
    if (!method.newmark.empty()) {
      nlohmann::json newmark;
      for (const PolarityDisplacement& displacement : method.newmark)
        newmark[displacement.polarity] = {{"displacement_m", displacement.block.permanent_displacement},
                                          {"sliding_episodes", episodes_json(displacement.block)}};
      newmark["governing_displacement_m"] = method.governing_displacement;
      newmark["yield_acceleration_m_s2"] = yield.coefficient * core::standard_gravity;
      entry["newmark"] = newmark;
      if (method.jibson.applicable)
        entry["jibson_2007"] = {{"critical_ratio", yield.coefficient * core::standard_gravity / c.earthquake->motion.peak_horizontal()},
                                {"displacement_m", method.jibson.displacement},
                                {"minus_one_sigma_m", method.jibson.lower},
                                {"plus_one_sigma_m", method.jibson.upper}};
      else
        entry["jibson_2007"] = {{"note", "k_y / a_max >= 1: no sliding expected"}};
    }
    methods.push_back(entry);
  }
  seismic["methods"] = methods;
  return seismic;
}

}  // namespace slopelab::lem
