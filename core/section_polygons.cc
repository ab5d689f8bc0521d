// Layer polygons of a Section and their validation with CGAL. Kept apart from
// section.cc so that the slow-to-compile CGAL headers appear in one
// translation unit and never in a hot path.
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "core/section.h"

namespace slopelab::core {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CgalPolygon = CGAL::Polygon_2<Kernel>;
using CgalPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

std::vector<double> merged_breakpoints(const Polyline& a, const Polyline& b) {
  std::vector<double> xs;
  for (const Point& p : a.vertices()) xs.push_back(p.x);
  for (const Point& p : b.vertices()) xs.push_back(p.x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end(),
                       [](double u, double v) { return v - u <= geometry_tolerance; }),
           xs.end());
  return xs;
}

// The pieces of the region between `top` and `bottom` where it has positive
// thickness, each as a counter-clockwise vertex list (bottom left to right,
// then top right to left).
std::vector<std::vector<Point>> thick_pieces(const Polyline& top,
                                             const Polyline& bottom) {
  const std::vector<double> xs = merged_breakpoints(top, bottom);
  auto thickness = [&](double x) { return top.value_at(x) - bottom.value_at(x); };
  std::vector<std::vector<Point>> pieces;
  std::size_t i = 0;
  while (i + 1 < xs.size()) {
    // A segment has positive thickness inside iff it does at either end or at its middle.
    auto thick_segment = [&](std::size_t k) {
      return thickness(0.5 * (xs[k] + xs[k + 1])) > geometry_tolerance;
    };
    if (!thick_segment(i)) { ++i; continue; }
    std::size_t j = i;
    while (j + 1 < xs.size() && thick_segment(j)) ++j;
    std::vector<Point> ring;
    for (std::size_t k = i; k <= j; ++k) ring.push_back({xs[k], bottom.value_at(xs[k])});
    for (std::size_t k = j + 1; k-- > i;) {
      const Point p{xs[k], top.value_at(xs[k])};
      const bool touches = thickness(xs[k]) <= geometry_tolerance;
      if (!touches) ring.push_back(p);  // ends with zero thickness are already there
    }
    pieces.push_back(std::move(ring));
    i = j;
  }
  return pieces;
}

CgalPolygon to_cgal(const std::vector<Point>& ring) {
  CgalPolygon polygon;
  for (const Point& p : ring) polygon.push_back(Kernel::Point_2(p.x, p.y));
  return polygon;
}

double overlap_area(const CgalPolygon& a, const CgalPolygon& b) {
  std::vector<CgalPolygonWithHoles> common;
  CGAL::intersection(a, b, std::back_inserter(common));
  double area = 0.0;
  for (const auto& piece : common) {
    area += CGAL::to_double(piece.outer_boundary().area());
    for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole)
      area -= std::abs(CGAL::to_double(hole->area()));
  }
  return area;
}

}  // namespace

void Section::build_polygons() {
  polygons_.clear();
  std::vector<CgalPolygon> cgal_polygons;
  for (std::size_t layer = 0; layer < n_layers(); ++layer) {
    for (auto& ring : thick_pieces(interfaces_[layer], interfaces_[layer + 1])) {
      CgalPolygon polygon = to_cgal(ring);
      if (!polygon.is_simple())
        throw std::invalid_argument("layer " + std::to_string(layer) +
                                    " forms a polygon that is not simple");
      if (polygon.orientation() != CGAL::COUNTERCLOCKWISE)
        throw std::invalid_argument("layer " + std::to_string(layer) +
                                    " forms a polygon with its bottom above its top");
      const double area = CGAL::to_double(polygon.area());
      polygons_.push_back({layer, std::move(ring), area});
      cgal_polygons.push_back(std::move(polygon));
    }
  }
  // Pairs whose bounding boxes share no area cannot overlap: only the
  // others go to the exact (and costly) intersection, so that a section of
  // thousands of stacked layers is checked in a fraction of a second rather
  // than the quadratically many intersections taking minutes.
  std::vector<CGAL::Bbox_2> boxes;
  for (const CgalPolygon& polygon : cgal_polygons) boxes.push_back(polygon.bbox());
  const auto boxes_share_area = [&](std::size_t a, std::size_t b) {
    const double width = std::min(boxes[a].xmax(), boxes[b].xmax()) - std::max(boxes[a].xmin(), boxes[b].xmin());
    const double height = std::min(boxes[a].ymax(), boxes[b].ymax()) - std::max(boxes[a].ymin(), boxes[b].ymin());
    return width > geometry_tolerance && height > geometry_tolerance;
  };
  for (std::size_t a = 0; a < cgal_polygons.size(); ++a)
    for (std::size_t b = a + 1; b < cgal_polygons.size(); ++b) {
      if (!boxes_share_area(a, b)) continue;
      const double area = overlap_area(cgal_polygons[a], cgal_polygons[b]);
      if (area > 1e-9) {
        std::ostringstream what;
        what << "layers " << polygons_[a].layer << " and " << polygons_[b].layer
             << " overlap (common area " << area << " m2)";
        throw std::invalid_argument(what.str());
      }
    }
  // The layers tile the region between ground and base: areas must add up.
  double layer_area = 0.0;
  for (const LayerPolygon& polygon : polygons_) layer_area += polygon.area;
  std::vector<Point> outline = surface().vertices();
  std::reverse(outline.begin(), outline.end());
  outline.insert(outline.begin(), {x_min(), base_});
  outline.insert(outline.begin() + 1, {x_max(), base_});
  const double total_area = CGAL::to_double(to_cgal(outline).area());
  if (std::abs(layer_area - total_area) > 1e-6 * std::max(1.0, total_area)) {
    std::ostringstream what;
    what << "the layers cover " << layer_area << " m2 of the " << total_area
         << " m2 between the ground and base";
    throw std::invalid_argument(what.str());
  }
}

}  // namespace slopelab::core
