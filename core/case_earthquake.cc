// [earthquake] (the ground motion: a record file or a synthetic motion) and
// [seismic] (yield acceleration and Newmark settings): key declarations and
// readers. The record is read with the case, so a bad record is an input
// error before any computation, like a bad key.
#include <filesystem>

#include "core/case_sections.h"
#include "core/ground_motion_record.h"
#include "core/schema_builders.h"

namespace slopelab::core {

namespace {

using namespace schema;

// The motion of a record file in m/s², or nothing (errors recorded).
std::optional<GroundMotion> read_record(const TableReader& table, const std::string& case_folder,
                                        Diagnostics& diagnostics, EarthquakeSettings& settings) {
  const auto file = table.string("record");
  const auto units = table.string("units");
  if (!file || !units) return std::nullopt;
  std::filesystem::path path(*file);
  if (path.is_relative() && !case_folder.empty()) path = std::filesystem::path(case_folder) / path;
  settings.record_path = path.string();
  settings.record_units = *units;
  MotionRecordReading reading = read_motion_record(path.string());
  if (!reading.errors.empty()) {
    table.error("record", "the record '" + path.string() + "' is not valid (expected " +
                              "time, horizontal acceleration[, vertical] per line; the problems follow)");
    for (std::string& message : reading.errors) diagnostics.add(std::move(message));
    return std::nullopt;
  }
  const double to_si = *units == "g" ? standard_gravity : 1.0;
  GroundMotion motion;
  motion.time = std::move(reading.record.time);
  for (double a : reading.record.horizontal) motion.horizontal.push_back(a * to_si);
  for (double a : reading.record.vertical) motion.vertical.push_back(a * to_si);
  motion.description = "record " + std::filesystem::path(*file).filename().string() + " (" +
                       std::to_string(motion.size()) + " samples, " + *units +
                       (motion.has_vertical() ? ", horizontal and vertical)" : ", horizontal)");
  return motion;
}

std::optional<GroundMotion> read_sine(const TableReader& sine) {
  const auto amplitude = sine.number("amplitude"), frequency = sine.number("frequency");
  const auto cycles = sine.number("cycles"), ramp = sine.number("ramp_cycles");
  const auto time_step = sine.number("time_step");
  if (!amplitude || !frequency || !cycles || !ramp || !time_step) return std::nullopt;
  if (2.0 * *ramp > *cycles) {
    sine.error("ramp_cycles", "ramp_cycles = " + format_number(*ramp) + " rises and falls over " +
                                  format_number(2.0 * *ramp) + " cycles, more than cycles = " +
                                  format_number(*cycles) + " (expected ramp_cycles <= cycles / 2)");
    return std::nullopt;
  }
  if (*time_step > 0.05 / *frequency) {
    sine.error("time_step", "time_step = " + format_number(*time_step) + " s samples a period of " +
                                format_number(1.0 / *frequency) + " s fewer than 20 times (expected at most " +
                                format_number(0.05 / *frequency) + " s)");
    return std::nullopt;
  }
  // 10^7 samples (80 MB per history) is a day of shaking at 100 samples/s.
  constexpr double max_samples = 1e7;
  const double samples = *cycles / *frequency / *time_step;
  if (samples > max_samples) {
    sine.error("time_step", "the sine would have " + format_number(samples) + " samples (" + format_number(*cycles) +
                                " cycles at " + format_number(*frequency) + " Hz every " + format_number(*time_step) +
                                " s; expected at most 1e+07)");
    return std::nullopt;
  }
  GroundMotion motion = sine_motion(*amplitude * standard_gravity, *frequency, *cycles, *ramp, *time_step);
  motion.description = "sine " + format_number(*amplitude) + " g, " + format_number(*frequency) + " Hz, " +
                       format_number(*cycles) + " cycles" +
                       (*ramp > 0.0 ? ", ramps of " + format_number(*ramp) + " cycles" : "");
  return motion;
}

std::optional<GroundMotion> read_pulse(const TableReader& pulse) {
  const auto amplitude = pulse.number("amplitude"), duration = pulse.number("duration");
  const auto quiet = pulse.number("quiet");
  if (!amplitude || !duration || !quiet) return std::nullopt;
  GroundMotion motion = rectangular_pulse(*amplitude * standard_gravity, *duration, *quiet);
  motion.description = "rectangular pulse " + format_number(*amplitude) + " g for " + format_number(*duration) + " s";
  return motion;
}

}  // namespace

std::vector<KeySpec> earthquake_schema_keys() {
  return {
      key("earthquake", K::table, "Ground motion of the base (slopelab seismic): exactly one of record, sine or pulse. Horizontal acceleration is positive towards +x of the section; the acceleration is linear between samples and the table velocity and displacement are its exact integrals."),
      key("earthquake.record", K::string, "Acceleration record: a text file (path relative to the case file) with one sample per line, time (s), horizontal acceleration and optionally vertical acceleration (upwards), separated by commas or blanks; '#' lines are comments and the first line may be a header. Times strictly increase."),
      choices(key("earthquake.units", K::string, "Units of the record's accelerations (required with record): g (9.81 m/s2, the gravity of the unit weights) or m/s2."), {"g", "m/s2"}),
      fallback(above(key("earthquake.scale", K::number, "Factor applied to the accelerations (not with target_peak)."), 0.0), 1.0),
      unit(above(key("earthquake.target_peak", K::number, "Scale the motion so that its peak horizontal acceleration is this (not with scale); applied before the baseline correction."), 0.0), "g"),
      choices(fallback_text(key("earthquake.baseline_correction", K::string, "none, or linear: subtract c0 + c1 t from each component so that the table's velocity and displacement are zero at the end of the motion (the table returns to rest where it started)."), "\"none\""),
              {"none", "linear"}),
      key("earthquake.sine", K::table, "Synthetic harmonic motion a = amplitude sin(2 pi f t), with linear ramps at the start and the end."),
      required(unit(above(key("earthquake.sine.amplitude", K::number, "Peak horizontal acceleration."), 0.0), "g")),
      required(unit(above(key("earthquake.sine.frequency", K::number, "Frequency."), 0.0), "Hz")),
      required(above(key("earthquake.sine.cycles", K::number, "Duration in periods (ramps included)."), 0.0)),
      fallback(at_least(key("earthquake.sine.ramp_cycles", K::number, "Periods over which the amplitude rises linearly from 0 at the start, and falls back to 0 at the end (at most cycles / 2)."), 0.0), 0.0),
      unit(fallback(above(key("earthquake.sine.time_step", K::number, "Sampling interval of the synthetic motion (at most 1/20 of the period)."), 0.0), 0.001), "s"),
      key("earthquake.pulse", K::table, "Rectangular acceleration pulse (Newmark 1965): amplitude for 0 <= t < duration, then 0."),
      required(unit(above(key("earthquake.pulse.amplitude", K::number, "Horizontal acceleration during the pulse (positive: towards +x)."), 0.0), "g")),
      required(unit(above(key("earthquake.pulse.duration", K::number, "Length of the pulse."), 0.0), "s")),
      unit(fallback(at_least(key("earthquake.pulse.quiet", K::number, "Time without acceleration recorded after the pulse."), 0.0), 0.0), "s"),
      key("seismic", K::table, "Settings of the seismic analysis (slopelab seismic): yield acceleration and Newmark sliding block."),
      fallback(range(key("seismic.yield_tolerance", K::number, "The yield coefficient k_y (FOS = 1 of the critical surface, re-searched at every k) is bisected to within this."), 1e-6, true, 0.01, true), 1e-4),
      fallback(range(key("seismic.max_coefficient", K::number, "Largest horizontal coefficient tried when bracketing k_y; a slope with FOS > 1 there reports k_y > max_coefficient."), 0.01, true, 5.0, true), 1.0),
      range(key("seismic.yield_coefficient", K::number, "A yield coefficient k_y known from elsewhere (a back-analysis, a published value): the sliding block uses it, and no limit-equilibrium search runs (the result's method is \"given\"). Needs [earthquake]."), 0.0, false, 5.0, true),
      choices(fallback_text(key("seismic.polarity", K::string, "Which sign of the record drives the sliding block: as-recorded, reversed, or both (each integrated; the larger displacement governs)."), "\"both\""),
              {"as-recorded", "reversed", "both"}),
      unit(fallback(range(key("seismic.sph_after_time", K::number, "SPH shaking table: simulated time after the motion ends, for the soil to come to rest."), 0.0, true, 100.0, true), 1.0), "s"),
      unit(fallback(range(key("seismic.failure_interval", K::number, "SPH shaking table: the successive failure surfaces are the plastic shear strain gained in consecutive intervals of this length."), 0.0, false, 1000.0, true), 1.0), "s"),
      fallback(range(key("seismic.failure_strain", K::number, "SPH shaking table: a particle is in an interval's failure band when its accumulated plastic shear strain grew by at least this within the interval."), 0.0, false, 10.0, true), 0.02),
      key("seismic.sensors", K::table_array, "SPH shaking table: displacement sensors (the lasers of a shaking-table test), one table each; each follows the soil particle nearest to its point at the start and reports its displacement relative to the table."),
      required(key("seismic.sensors.name", K::string, "Name of the sensor (a column of sensors.csv).")),
      required(unit(key("seismic.sensors.x", K::number, "x of the sensor's point, in the soil or on its surface."), "m")),
      required(unit(key("seismic.sensors.y", K::number, "Elevation of the sensor's point."), "m")),
      choices(fallback_text(key("seismic.sensors.direction", K::string, "Which displacement it measures: horizontal (positive towards +x) or vertical (positive upwards)."), "\"horizontal\""),
              {"horizontal", "vertical"}),
  };
}

std::optional<EarthquakeSettings> read_earthquake(const TableReader& top, const std::string& case_folder,
                                                  Diagnostics& diagnostics) {
  const auto table = top.table("earthquake");
  if (!table) return std::nullopt;
  EarthquakeSettings settings;
  settings.source_line = table->line();
  const auto sine = table->table("sine");
  const auto pulse = table->table("pulse");
  const int sources = int(table->has("record")) + int(sine.has_value()) + int(pulse.has_value());
  if (sources != 1) {
    top.error("earthquake", std::to_string(sources) +
                         " ground motions given (expected exactly one of record, sine or pulse)");
    return std::nullopt;
  }
  if (!table->has("record") && table->has("units"))
    table->error("units", "units are those of a record file (expected units only with record; sine and pulse amplitudes are in g)");
  if (table->has("record") && !table->has("units"))
    table->error("record", "a record needs its units (expected units = \"g\" or \"m/s2\")");
  if (table->has("scale") && table->has("target_peak"))
    table->error("target_peak", "both scale and target_peak given (expected one of them)");
  std::optional<GroundMotion> motion;
  if (table->has("record")) {
    settings.source = EarthquakeSettings::Source::record;
    if (table->has("units")) motion = read_record(*table, case_folder, diagnostics, settings);
  } else if (sine) {
    settings.source = EarthquakeSettings::Source::sine;
    motion = read_sine(*sine);
  } else {
    settings.source = EarthquakeSettings::Source::pulse;
    motion = read_pulse(*pulse);
  }
  if (!motion) return std::nullopt;
  settings.scale = table->number("scale").value_or(settings.scale);
  if (const auto target = table->has("target_peak") ? table->number("target_peak") : std::nullopt) {
    const double peak = motion->peak_horizontal();
    if (!(peak > 0.0)) {
      table->error("target_peak", "the motion has no horizontal acceleration to scale (expected a record with a non-zero horizontal column)");
      return std::nullopt;
    }
    settings.scale = *target * standard_gravity / peak;
  }
  if (settings.scale != 1.0) {
    scale_motion(*motion, settings.scale);
    motion->description += ", scaled by " + format_number(settings.scale);
  }
  if (table->string("baseline_correction").value_or("none") == "linear") correct_baseline_linear(*motion);
  settings.motion = std::move(*motion);
  return settings;
}

std::optional<SeismicSettings> read_seismic(const TableReader& top) {
  const auto table = top.table("seismic");
  if (!table) return std::nullopt;
  SeismicSettings settings;
  settings.yield_tolerance = table->number("yield_tolerance").value_or(settings.yield_tolerance);
  settings.max_coefficient = table->number("max_coefficient").value_or(settings.max_coefficient);
  settings.polarity = table->string("polarity").value_or(settings.polarity);
  settings.source_line = table->line();
  settings.sph_after_time = table->number("sph_after_time").value_or(settings.sph_after_time);
  settings.failure_interval = table->number("failure_interval").value_or(settings.failure_interval);
  settings.failure_strain = table->number("failure_strain").value_or(settings.failure_strain);
  for (const TableReader& sensor_table : table->table_array("sensors")) {
    SeismicSettings::Sensor sensor;
    sensor.source_line = sensor_table.line();
    const auto name = sensor_table.string("name");
    const auto x = sensor_table.number("x"), y = sensor_table.number("y");
    if (!name || !x || !y) continue;
    for (const SeismicSettings::Sensor& earlier : settings.sensors)
      if (earlier.name == *name)
        sensor_table.error("name", "sensor '" + *name + "' is named twice (expected a different name per sensor)");
    sensor.name = *name;
    sensor.x = *x;
    sensor.y = *y;
    sensor.direction = sensor_table.string("direction").value_or(sensor.direction);
    settings.sensors.push_back(sensor);
  }
  if (table->has("yield_coefficient")) {
    settings.yield_coefficient = table->number("yield_coefficient");
    if (!top.has("earthquake"))
      table->error("yield_coefficient", "a given yield coefficient is for the sliding block (expected an [earthquake] table with the motion)");
  }
  return settings;
}

}  // namespace slopelab::core
