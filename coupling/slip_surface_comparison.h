#pragma once
// How close a slip surface found by FE or SPH strength reduction (a polyline
// from one ground crossing to the other) is to the LEM's critical circle on
// the same section (the SPH and the FE strength reduction use the same
// metrics):
//   - mean and maximum distance of the slip line from the circle, | |p − c| − r |,
//     sampled uniformly along the line, divided by the slope height;
//   - intersection over union of the two sliding masses (the regions between
//     the ground and each slip surface), by exact polygon booleans (CGAL).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/case.h"
#include "core/point.h"
#include "core/pore_pressure_field.h"
#include "core/section.h"
#include "lem/lem_analysis.h"
#include "lem/slice_geometry.h"

namespace slopelab::coupling {

struct SlipComparison {
  double slope_height = 0.0;             // m, highest minus lowest ground
  double mean_distance_over_height = 0.0;
  double max_distance_over_height = 0.0;
  double mass_intersection_over_union = 0.0;
  double line_mass_area = 0.0;    // m2, sliding mass above the slip line
  double circle_mass_area = 0.0;  // m2, sliding mass above the circle
};

// The sliding mass above `circle` as a closed ring (ground between the
// crossings, then the arc), case coordinates; empty if the circle does not
// cut the ground twice inside the section.
std::vector<core::Point> circle_sliding_mass(const core::Section& section, const lem::Circle& circle,
                                             int n_arc_points = 200);

// The sliding mass above `slip_line` (its ends on or near the ground): the
// soil below the ground and above the line's lower envelope, so a line that
// runs along the ground for a while, doubles back or loops is still
// measured. Its largest piece as a closed ring (counter-clockwise).
std::vector<core::Point> line_sliding_mass(const core::Section& section,
                                           std::vector<core::Point> slip_line);

// Throws std::invalid_argument if the line has fewer than two points or the
// circle does not cut the ground twice.
SlipComparison compare_slip_surfaces(const core::Section& section,
                                     const std::vector<core::Point>& slip_line,
                                     const lem::Circle& circle);

// The same against a non-circular LEM surface (its vertices under the mass,
// case coordinates): the distance to it is the distance to the polyline.
SlipComparison compare_slip_surfaces(const core::Section& section,
                                     const std::vector<core::Point>& slip_line,
                                     const std::vector<core::Point>& lem_surface);

// The LEM surface a strength reduction is compared with and started from:
// Bishop's, else the first method's with a FOS; null when none.
const lem::CriticalSurface* bishop_or_first(const std::vector<lem::CriticalSurface>& critical);

// A strength reduction's slip line (FOS `fos`, found by `solver`: "fem" or
// "sph") against the LEM's Bishop circle, or its first method's: `given`
// when the caller has searched already, else a fresh search with `water`.
// The metrics above plus both FOS, or a "status" saying why not compared.
nlohmann::json compare_slip_line_with_lem(const core::Case& study_case, const core::PorePressureField& water,
                                          double fos, const std::vector<core::Point>& slip_line,
                                          const std::string& solver, const lem::CriticalSurface* given);

}  // namespace slopelab::coupling
