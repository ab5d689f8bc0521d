#pragma once
// The yield (critical) acceleration of a slope: the horizontal pseudo-static
// coefficient k_y at which the critical slip surface has FOS = 1. The
// critical surface moves as k grows, so every trial k repeats the whole
// search of [lem.search]; k_y is bracketed from k = 0 upwards and then
// bisected. The pore pressures are those of the analysis' water field.
#include <string>
#include <vector>

#include "core/case.h"
#include "core/pore_pressure_field.h"
#include "lem/lem_analysis.h"

namespace slopelab::lem {

struct YieldTrial {
  double coefficient = 0.0;  // k
  double fos = 0.0;          // of the critical surface at k
};

struct YieldAcceleration {
  enum class Status {
    found,             // FOS(k_y) = 1 within the tolerance
    fails_statically,  // FOS < 1 at k = 0: k_y = 0, the slope is not stable without shaking
    above_maximum,     // FOS >= 1 at the largest k tried: k_y > max_coefficient
    given,             // seismic.yield_coefficient: no search
  };
  std::string method;
  Status status = Status::found;
  double coefficient = 0.0;  // k_y (0 when failing statically, max_coefficient when above it)
  double static_fos = 0.0;   // FOS at k = 0
  CriticalSurface surface;   // the critical surface at the trial closest to FOS = 1
  double surface_coefficient = 0.0;  // the k of that trial
  std::vector<YieldTrial> trials;  // every search, in the order run
  // What makes k_y doubtful: an FOS that rises with k (the critical surface
  // of a larger k is outside the search), or a warning of a trial's search
  // (m_alpha), each once.
  std::vector<std::string> warnings;
};

// One result per method of [lem], in its order. Throws NoAdmissibleCircle
// when the search finds no surface at some k.
std::vector<YieldAcceleration> find_yield_accelerations(const core::Case& study_case,
                                                        const core::PorePressureField& water, double tolerance,
                                                        double max_coefficient);

const char* status_name(YieldAcceleration::Status status);

}  // namespace slopelab::lem
