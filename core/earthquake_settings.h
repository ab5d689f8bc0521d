#pragma once
// [earthquake] (the ground motion) and [seismic] (the seismic analysis of
// `slopelab seismic`), read and converted to SI.
#include <optional>
#include <string>
#include <vector>

#include "core/case_schema.h"
#include "core/ground_motion.h"

namespace slopelab::core {

struct EarthquakeSettings {
  enum class Source { record, sine, pulse };
  Source source = Source::record;
  std::string record_path;       // resolved against the case file's folder
  std::string record_units;      // "g" or "m/s2"
  double scale = 1.0;            // factor applied (from scale or target_peak)
  GroundMotion motion;           // scaled and corrected, m/s²
  int source_line = 0;
};

struct SeismicSettings {
  // Yield acceleration: k_y to within this, searched up to max_coefficient.
  double yield_tolerance = declared_number("seismic.yield_tolerance");
  double max_coefficient = declared_number("seismic.max_coefficient");
  // Which sign of the record drives the block down the slope: as recorded
  // (positive acceleration towards +x), reversed, or both (the larger governs).
  std::string polarity = declared_text("seismic.polarity");
  // A yield coefficient known from elsewhere (a back-analysis, an FE or
  // published k_y): Newmark's block uses it and no LEM search runs.
  std::optional<double> yield_coefficient;

  // The SPH shaking table (slopelab seismic --solver sph).
  // Simulated time after the motion ends (the soil comes to rest).
  double sph_after_time = declared_number("seismic.sph_after_time");
  // The successive failure surfaces: the plastic shear strain gained in each
  // interval of this length, a particle in the band when it gained this much.
  double failure_interval = declared_number("seismic.failure_interval");
  double failure_strain = declared_number("seismic.failure_strain");
  // Displacement sensors (the shaking-table lasers): the soil particle
  // nearest to (x, y) at the start, its displacement relative to the table.
  struct Sensor {
    std::string name;
    double x = 0.0, y = 0.0;         // m
    std::string direction = "horizontal";  // or "vertical"
    int source_line = 0;
  };
  std::vector<Sensor> sensors;
  int source_line = 0;
};

}  // namespace slopelab::core
