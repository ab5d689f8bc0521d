#include "coupling/slip_surface_comparison.h"

#include <limits>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "core/dry.h"

namespace slopelab::coupling {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CgalPolygon = CGAL::Polygon_2<Kernel>;
using CgalPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using CgalPolygonSet = CGAL::Polygon_set_2<Kernel>;

CgalPolygon to_cgal(const std::vector<core::Point>& ring) {
  CgalPolygon polygon;
  for (const core::Point& p : ring) {
    const Kernel::Point_2 point(p.x, p.y);
    if (polygon.size() == 0 || *(polygon.vertices_end() - 1) != point) polygon.push_back(point);
  }
  if (polygon.size() > 1 && polygon[0] == *(polygon.vertices_end() - 1)) polygon.erase(polygon.vertices_end() - 1);
  if (polygon.size() >= 3 && polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
  return polygon;
}

double area_of(const CgalPolygonSet& set) {
  std::vector<CgalPolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  double area = 0.0;
  for (const auto& piece : pieces) {
    area += CGAL::to_double(piece.outer_boundary().area());
    for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole)
      area -= std::abs(CGAL::to_double(hole->area()));
  }
  return area;
}

// The soil: below the ground line across the whole section, down to `bottom`.
CgalPolygon below_ground(const core::Section& section, double bottom) {
  std::vector<core::Point> ring = section.surface().vertices();
  ring.push_back({ring.back().x, bottom});
  ring.push_back({ring.front().x, bottom});
  return to_cgal(ring);
}

// Everything above the polyline up to `top`: the union of the strips above
// its segments. Built this way (not as one ring of line + ground) so that a
// slip line that runs along the ground for a while (an FE or SPH ridge often
// follows the surface in front of the toe), doubles back or loops still
// gives a valid region: the lower envelope of the line.
CgalPolygonSet above_polyline(const std::vector<core::Point>& line, double top) {
  std::vector<CgalPolygon> strips;
  for (std::size_t i = 1; i < line.size(); ++i) {
    core::Point a = line[i - 1], b = line[i];
    if (a.x == b.x) continue;  // vertical: no width
    if (a.x > b.x) std::swap(a, b);
    strips.push_back(to_cgal({a, b, {b.x, top}, {a.x, top}}));
  }
  CgalPolygonSet region;
  region.join(strips.begin(), strips.end());
  return region;
}

double ground_top(const core::Section& section) {
  double top = section.surface().vertices().front().y;
  for (const core::Point& p : section.surface().vertices()) top = std::max(top, p.y);
  return top;
}

// The sliding mass above `slip_line`: below the ground and above the line.
CgalPolygonSet line_mass_region(const core::Section& section, const std::vector<core::Point>& slip_line) {
  double bottom = section.surface().vertices().front().y;
  for (const core::Point& p : section.surface().vertices()) bottom = std::min(bottom, p.y);
  for (const core::Point& p : slip_line) bottom = std::min(bottom, p.y);
  double top = ground_top(section);
  for (const core::Point& p : slip_line) top = std::max(top, p.y);
  CgalPolygonSet mass = above_polyline(slip_line, top + 1.0);
  mass.intersection(below_ground(section, bottom - 1.0));
  return mass;
}

std::vector<core::Point> from_cgal(const CgalPolygon& polygon) {
  std::vector<core::Point> ring;
  for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
    ring.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  return ring;
}

double polyline_length(const std::vector<core::Point>& line) {
  double length = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i)
    length += std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
  return length;
}

}  // namespace

namespace {

// The lower arc of `circle` between the LEM's entry and exit (case x), as a
// polyline of n_arc_points chords; empty if the circle does not cut the
// ground twice inside the section.
std::vector<core::Point> lower_arc(const core::Section& section, const lem::Circle& circle, int n_arc_points) {
  // The LEM's own slice geometry finds where the lower arc leaves the ground.
  const core::Dry dry;
  lem::SliceGeometryOptions options;
  options.n_slices = 3;
  const lem::SliceGeometry geometry(section, {}, dry, options);
  lem::SlipSurface surface;
  const lem::Circle canonical{geometry.to_canonical_x(circle.x), circle.y, circle.r};
  if (geometry.build(canonical, surface) != lem::Rejection::none) return {};
  double x_a = geometry.to_case_x(surface.slices.front().x_left);
  double x_b = geometry.to_case_x(surface.slices.back().x_right);
  if (x_a > x_b) std::swap(x_a, x_b);
  std::vector<core::Point> arc;
  for (int i = 0; i <= n_arc_points; ++i) {
    const double x = x_a + (x_b - x_a) * i / n_arc_points;
    const double dx = x - circle.x;
    arc.push_back({x, circle.y - std::sqrt(std::max(0.0, circle.r * circle.r - dx * dx))});
  }
  return arc;
}

std::vector<core::Point> largest_ring(const CgalPolygonSet& set) {
  std::vector<CgalPolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  const CgalPolygonWithHoles* largest = nullptr;
  for (const auto& piece : pieces)
    if (!largest || piece.outer_boundary().area() > largest->outer_boundary().area()) largest = &piece;
  return largest ? from_cgal(largest->outer_boundary()) : std::vector<core::Point>{};
}

}  // namespace

// The circle's mass is built like a slip line's (below the ground and above
// the arc), so an arc that dips under the ground in front of the toe and
// comes up again, or grazes it, still gives a valid region.
std::vector<core::Point> circle_sliding_mass(const core::Section& section, const lem::Circle& circle,
                                             int n_arc_points) {
  const std::vector<core::Point> arc = lower_arc(section, circle, n_arc_points);
  if (arc.empty()) return {};
  return largest_ring(line_mass_region(section, arc));
}

std::vector<core::Point> line_sliding_mass(const core::Section& section,
                                           std::vector<core::Point> slip_line) {
  if (slip_line.size() < 2) return {};
  return largest_ring(line_mass_region(section, slip_line));
}

namespace {

// Distance from (x, y) to the polyline.
double distance_to(const std::vector<core::Point>& line, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < line.size(); ++k) {
    const double ax = line[k - 1].x, ay = line[k - 1].y, bx = line[k].x, by = line[k].y;
    const double length_squared = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
    const double t = length_squared > 0.0 ? std::clamp(((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / length_squared, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(x - (ax + t * (bx - ax)), y - (ay + t * (by - ay))));
  }
  return best;
}

// The metrics of compare_slip_surfaces between the slip line and a LEM
// surface given as `lem_line` (its mass) and `distance(x, y)` to it.
template <class Distance>
SlipComparison compare_with(const core::Section& section, const std::vector<core::Point>& slip_line,
                            const std::vector<core::Point>& lem_line, const Distance& distance_to_lem) {
  SlipComparison comparison;
  double ground_min = section.surface().vertices().front().y, ground_max = ground_min;
  for (const core::Point& p : section.surface().vertices()) {
    ground_min = std::min(ground_min, p.y);
    ground_max = std::max(ground_max, p.y);
  }
  comparison.slope_height = ground_max - ground_min;
  // Distances at 1000 points spaced evenly along the slip line.
  const int n_samples = 1000;
  const double length = polyline_length(slip_line);
  double sum = 0.0, max_distance = 0.0;
  std::size_t segment = 1;
  double segment_start = 0.0;
  for (int i = 0; i <= n_samples; ++i) {
    const double s = length * i / n_samples;
    auto segment_length = [&](std::size_t k) {
      return std::hypot(slip_line[k].x - slip_line[k - 1].x, slip_line[k].y - slip_line[k - 1].y);
    };
    while (segment + 1 < slip_line.size() && segment_start + segment_length(segment) < s) {
      segment_start += segment_length(segment);
      ++segment;
    }
    const core::Point& a = slip_line[segment - 1];
    const core::Point& b = slip_line[segment];
    const double piece = segment_length(segment);
    const double t = piece > 0.0 ? std::clamp((s - segment_start) / piece, 0.0, 1.0) : 0.0;
    const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
    const double distance = distance_to_lem(x, y);
    sum += distance;
    max_distance = std::max(max_distance, distance);
  }
  comparison.mean_distance_over_height = sum / (n_samples + 1) / comparison.slope_height;
  comparison.max_distance_over_height = max_distance / comparison.slope_height;
  const CgalPolygonSet circle_mass = line_mass_region(section, lem_line);
  const CgalPolygonSet line_mass = line_mass_region(section, slip_line);
  comparison.circle_mass_area = area_of(circle_mass);
  comparison.line_mass_area = area_of(line_mass);
  CgalPolygonSet common = circle_mass;
  common.intersection(line_mass);
  const double intersection = area_of(common);
  const double union_area = comparison.circle_mass_area + comparison.line_mass_area - intersection;
  comparison.mass_intersection_over_union = union_area > 0.0 ? intersection / union_area : 0.0;
  return comparison;
}

}  // namespace

SlipComparison compare_slip_surfaces(const core::Section& section,
                                     const std::vector<core::Point>& slip_line,
                                     const lem::Circle& circle) {
  if (slip_line.size() < 2) throw std::invalid_argument("a slip line needs at least two points");
  const std::vector<core::Point> arc = lower_arc(section, circle, 200);
  if (arc.empty()) throw std::invalid_argument("the circle does not cut the ground twice inside the section");
  return compare_with(section, slip_line, arc, [&](double x, double y) {
    return std::abs(std::hypot(x - circle.x, y - circle.y) - circle.r);
  });
}

SlipComparison compare_slip_surfaces(const core::Section& section,
                                     const std::vector<core::Point>& slip_line,
                                     const std::vector<core::Point>& lem_surface) {
  if (slip_line.size() < 2) throw std::invalid_argument("a slip line needs at least two points");
  if (lem_surface.size() < 2) throw std::invalid_argument("the LEM surface needs at least two points");
  return compare_with(section, slip_line, lem_surface,
                      [&](double x, double y) { return distance_to(lem_surface, x, y); });
}

const lem::CriticalSurface* bishop_or_first(const std::vector<lem::CriticalSurface>& critical) {
  const lem::CriticalSurface* chosen = nullptr;
  for (const auto& surface : critical)
    if (surface.fos > 0.0 && (!chosen || surface.method == "bishop")) chosen = &surface;
  return chosen;
}

nlohmann::json compare_slip_line_with_lem(const core::Case& study_case, const core::PorePressureField& water,
                                          double fos, const std::vector<core::Point>& slip_line,
                                          const std::string& solver, const lem::CriticalSurface* given) {
  if (!study_case.lem) return {{"status", "no [lem] table: no LEM circle to compare with"}};
  lem::LemAnalysisResult lem_result;
  if (!given) lem_result = lem::run_lem_analysis(study_case, water);
  const lem::CriticalSurface* chosen = given && given->fos > 0.0 ? given : bishop_or_first(lem_result.critical);
  if (!chosen) return {{"status", "the LEM found no admissible slip surface"}};
  nlohmann::json comparison{{"method", chosen->method},
                            {"lem_fos", chosen->fos},
                            {"fos_ratio_" + solver + "_over_lem", fos / chosen->fos},
                            {"fos_difference", fos - chosen->fos},
                            };
  if (chosen->polyline.empty()) {
    comparison["circle"] = {{"x", chosen->circle.x}, {"y", chosen->circle.y}, {"r", chosen->circle.r}};
  } else {
    comparison["surface"] = nlohmann::json::array();
    for (const core::Point& p : chosen->polyline) comparison["surface"].push_back({p.x, p.y});
  }
  try {
    const SlipComparison metrics =
        chosen->polyline.empty() ? compare_slip_surfaces(study_case.section, slip_line, chosen->circle)
                                 : compare_slip_surfaces(study_case.section, slip_line, chosen->polyline);
    comparison["mean_distance_over_height"] = metrics.mean_distance_over_height;
    comparison["max_distance_over_height"] = metrics.max_distance_over_height;
    comparison["mass_intersection_over_union"] = metrics.mass_intersection_over_union;
    comparison["slip_line_mass_area"] = metrics.line_mass_area;
    comparison["circle_mass_area"] = metrics.circle_mass_area;
    comparison["status"] = "compared";
  } catch (const std::exception& error) {
    comparison["status"] = std::string("not compared: ") + error.what();
  }
  return comparison;
}

}  // namespace slopelab::coupling
