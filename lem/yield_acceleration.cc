#include "lem/yield_acceleration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace slopelab::lem {

namespace {

// The critical surface of one method at one coefficient.
class CoefficientSearch {
 public:
  CoefficientSearch(const core::Case& study_case, const core::PorePressureField& water, const std::string& method)
      : case_(study_case), water_(water) {
    case_.lem->methods = {method};
    case_.lem->probabilistic.reset();  // the deterministic FOS only
  }

  YieldTrial run(double coefficient, YieldAcceleration& result) {
    case_.lem->seismic_kh = coefficient;
    LemAnalysisResult analysis = run_lem_analysis(case_, water_);
    const CriticalSurface& critical = analysis.critical.front();
    if (!(critical.fos > 0.0))
      throw NoAdmissibleCircle(case_.path + ":" + std::to_string(case_.lem->search_line) + ":1: " +
                               case_.lem->search_key + ": no admissible slip surface for " + result.method +
                               " at the seismic coefficient k = " + std::to_string(coefficient) +
                               " (expected a search that finds a surface for every k up to k_y)");
    const YieldTrial trial{coefficient, critical.fos};
    note_rise(trial, result);
    for (const std::string& warning : analysis.warnings) add_once(result.warnings, warning);
    result.trials.push_back(trial);
    if (result.trials.size() == 1 || std::abs(critical.fos - 1.0) < std::abs(result.surface.fos - 1.0)) {
      result.surface = critical;
      result.surface_coefficient = coefficient;
    }
    return trial;
  }

 private:
  static void add_once(std::vector<std::string>& warnings, const std::string& warning) {
    if (std::find(warnings.begin(), warnings.end(), warning) == warnings.end()) warnings.push_back(warning);
  }
  // The FOS of the critical surface cannot rise with k: a larger k adds
  // to every surface's driving force and none to its resistance (Bishop's
  // normal forces do not see it), and the set of surfaces searched is the
  // same. A rise means the search missed the critical surface of the
  // larger k — a grid, radius range or section end too tight for it, or
  // surfaces the method could not solve there.
  void note_rise(const YieldTrial& trial, YieldAcceleration& result) {
    if (rise_reported_) return;
    for (const YieldTrial& earlier : result.trials)
      if (earlier.coefficient < trial.coefficient && trial.fos > earlier.fos + rise_tolerance) {
        std::ostringstream warning;
        warning << result.method << ": the FOS rises with k, from " << earlier.fos << " at k = " << earlier.coefficient
                << " to " << trial.fos << " at k = " << trial.coefficient
                << "; the search did not find the critical surface of the larger k (a grid, radius range or "
                   "section too small for it, or surfaces the method could not solve there), so k_y is not reliable";
        result.warnings.push_back(warning.str());
        rise_reported_ = true;
        return;
      }
  }
  static constexpr double rise_tolerance = 1e-3;  // of the FOS: the searches' own precision

  core::Case case_;
  bool rise_reported_ = false;  // the first rise only
  const core::PorePressureField& water_;
};

YieldAcceleration find_for_method(const core::Case& study_case, const core::PorePressureField& water,
                                  const std::string& method, double tolerance, double max_coefficient) {
  YieldAcceleration result;
  result.method = method;
  CoefficientSearch search(study_case, water, method);
  YieldTrial low = search.run(0.0, result);
  result.static_fos = low.fos;
  if (low.fos < 1.0) {
    result.status = YieldAcceleration::Status::fails_statically;
    return result;
  }
  // Bracket: double k from 0.05 until the FOS falls below 1.
  YieldTrial high = low;
  for (double k = std::min(0.05, max_coefficient);; k = std::min(2.0 * k, max_coefficient)) {
    high = search.run(k, result);
    if (high.fos < 1.0) break;
    low = high;
    if (k >= max_coefficient) {
      result.status = YieldAcceleration::Status::above_maximum;
      result.coefficient = max_coefficient;
      return result;
    }
  }
  // Bisect: FOS(low) >= 1 > FOS(high).
  while (high.coefficient - low.coefficient > tolerance) {
    const YieldTrial middle = search.run(0.5 * (low.coefficient + high.coefficient), result);
    (middle.fos >= 1.0 ? low : high) = middle;
  }
  // Within the final bracket, where FOS(k) is nearly linear.
  result.coefficient = low.coefficient + (high.coefficient - low.coefficient) * (low.fos - 1.0) / (low.fos - high.fos);
  return result;
}

}  // namespace

std::vector<YieldAcceleration> find_yield_accelerations(const core::Case& study_case,
                                                        const core::PorePressureField& water, double tolerance,
                                                        double max_coefficient) {
  std::vector<YieldAcceleration> results;
  for (const std::string& method : study_case.lem->methods)
    results.push_back(find_for_method(study_case, water, method, tolerance, max_coefficient));
  return results;
}

const char* status_name(YieldAcceleration::Status status) {
  switch (status) {
    case YieldAcceleration::Status::found: return "found";
    case YieldAcceleration::Status::fails_statically: return "fails statically";
    case YieldAcceleration::Status::above_maximum: return "above max_coefficient";
    case YieldAcceleration::Status::given: return "given";
  }
  return "";
}

}  // namespace slopelab::lem
