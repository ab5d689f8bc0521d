// Ground motions: the record reader's errors (file, line, column), the
// [earthquake] table, and the table motion against closed-form integrals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../case_error_support.h"
#include "../test_support.h"
#include "core/case.h"
#include "core/ground_motion.h"
#include "core/ground_motion_record.h"

namespace slopelab::core {
namespace {

namespace fs = std::filesystem;
using testing::case_errors;
using testing::expect_case_message;

std::vector<std::string> record_errors(const std::string& text) {
  return parse_motion_record(text, "motion.csv").errors;
}

TEST(MotionRecord, ReadsCommentsHeaderAndThreeColumns) {
  const auto reading = parse_motion_record(
      "# station XYZ, component N00E\n"
      "time_s, ah_g, av_g\n"
      "0.00, 0.0, 0.0\n"
      "0.01, +0.12, -0.03\n"
      "\n"
      "0.02, -1.5e-1, 2e-2\r\n",
      "motion.csv");
  ASSERT_TRUE(reading.errors.empty()) << reading.errors.front();
  EXPECT_EQ(reading.record.time, (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(reading.record.horizontal, (std::vector<double>{0.0, 0.12, -0.15}));
  EXPECT_EQ(reading.record.vertical, (std::vector<double>{0.0, -0.03, 0.02}));
}

TEST(MotionRecord, ReadsBlankSeparatedTwoColumns) {
  const auto reading = parse_motion_record("0.0   0.0\n0.005\t0.25\n0.010 -0.25\n", "motion.txt");
  ASSERT_TRUE(reading.errors.empty()) << reading.errors.front();
  EXPECT_EQ(reading.record.horizontal, (std::vector<double>{0.0, 0.25, -0.25}));
  EXPECT_TRUE(reading.record.vertical.empty());
}

TEST(MotionRecord, NamesLineAndColumnOfEveryProblem) {
  auto errors = record_errors("t,a\n0.0,0.1\n0.1,abc\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("motion.csv:3:5: column 2 (horizontal acceleration): 'abc' is not a finite number", 0), 0u)
      << errors[0];

  errors = record_errors("0.0,0.1\n0.1,nan\n0.2,inf\n");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].rfind("motion.csv:2:5:", 0), 0u) << errors[0];
  EXPECT_EQ(errors[1].rfind("motion.csv:3:5:", 0), 0u) << errors[1];

  errors = record_errors("0.0,0.1\n0.1,0.2\n0.1,0.3\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("motion.csv:3:1: column 1 (time): 0.1 s does not follow 0.1 s", 0), 0u) << errors[0];
  EXPECT_NE(errors[0].find("expected strictly increasing times"), std::string::npos);

  errors = record_errors("0.0\n0.1\n");
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].rfind("motion.csv:1:1: 1 column (expected time, horizontal acceleration", 0), 0u) << errors[0];

  errors = record_errors("0.0,0.1,0.0\n0.1,0.2\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("motion.csv:2:1: 2 columns where the lines before have 3"), std::string::npos) << errors[0];

  errors = record_errors("0,1,2,3\n");
  EXPECT_NE(errors.at(0).find("4 columns"), std::string::npos) << errors[0];
}

TEST(MotionRecord, EmptyOrSingleSampleIsAnError) {
  for (const std::string text : {"", "# only a comment\n", "time,a\n", "0.0,0.1\n"}) {
    const auto errors = record_errors(text);
    ASSERT_EQ(errors.size(), 1u) << text;
    EXPECT_NE(errors[0].find("(expected at least two lines"), std::string::npos) << errors[0];
  }
  const auto missing = read_motion_record("/nonexistent/motion.csv");
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_EQ(missing.errors[0].rfind("/nonexistent/motion.csv:1:1: cannot open the record", 0), 0u);
}

TEST(MotionRecord, ReportsAtMostTwentyProblemsThenACount) {
  std::string text = "0,0\n";
  for (int i = 1; i <= 30; ++i) text += std::to_string(i) + ",x\n";
  const auto errors = record_errors(text);
  ASSERT_EQ(errors.size(), 21u);
  EXPECT_EQ(errors.back(), "motion.csv: and 10 more errors in the record");
}

// Constant acceleration a0 from rest: v = a0 t and d = a0 t²/2 exactly; a
// ramp a = j t: v = j t²/2, d = j t³/6, also exact (linear between samples).
TEST(TableMotion, IntegratesLinearAccelerationExactly) {
  std::vector<double> time, constant, ramp;
  for (int i = 0; i <= 100; ++i) {
    time.push_back(0.013 * i);
    constant.push_back(2.5);
    ramp.push_back(4.0 * 0.013 * i);
  }
  const TableMotion flat = integrate_table_motion(time, constant);
  const TableMotion rising = integrate_table_motion(time, ramp);
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double t = time[i];
    EXPECT_NEAR(flat.velocity[i], 2.5 * t, 1e-12);
    EXPECT_NEAR(flat.displacement[i], 1.25 * t * t, 1e-12);
    EXPECT_NEAR(rising.velocity[i], 2.0 * t * t, 1e-12);
    EXPECT_NEAR(rising.displacement[i], 4.0 * t * t * t / 6.0, 1e-12);
  }
}

// a = A sin ωt from rest: v = A/ω (1 − cos ωt), d = A/ω (t − sin(ωt)/ω).
TEST(TableMotion, SineMotionMatchesItsIntegrals) {
  const double amplitude = 0.3 * standard_gravity, frequency = 2.0, omega = 2.0 * M_PI * frequency;
  const GroundMotion sine = sine_motion(amplitude, frequency, 5.0, 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(sine.time.back(), 2.5);
  EXPECT_NEAR(sine.peak_horizontal(), amplitude, 1e-3 * amplitude);
  const TableMotion table = integrate_table_motion(sine.time, sine.horizontal);
  for (std::size_t i = 0; i < sine.size(); i += 97) {
    const double t = sine.time[i];
    EXPECT_NEAR(table.velocity[i], amplitude / omega * (1.0 - std::cos(omega * t)), 1e-5);
    EXPECT_NEAR(table.displacement[i], amplitude / omega * (t - std::sin(omega * t) / omega), 1e-5);
  }
}

// The linear baseline brings the table back to rest where it started, and
// changes a motion that already does so by nothing.
TEST(TableMotion, LinearBaselineEndsAtRestWithoutDrift) {
  GroundMotion sine = sine_motion(0.2 * standard_gravity, 1.5, 6.0, 0.0, 1e-3);
  sine.vertical = sine.horizontal;
  for (double& a : sine.vertical) a = 0.5 * a + 0.3;  // an offset that would drift
  const TableMotion before = integrate_table_motion(sine.time, sine.horizontal);
  EXPECT_GT(std::abs(before.displacement.back()), 0.1);  // the sine alone drifts
  correct_baseline_linear(sine);
  EXPECT_EQ(sine.baseline_correction, "linear");
  for (const auto* component : {&sine.horizontal, &sine.vertical}) {
    const TableMotion after = integrate_table_motion(sine.time, *component);
    EXPECT_NEAR(after.velocity.back(), 0.0, 1e-12);
    EXPECT_NEAR(after.displacement.back(), 0.0, 1e-12);
  }
  // One full velocity cycle each way: at rest at the origin at t = 8 s.
  GroundMotion still;
  still.time = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  still.horizontal = {0, 1, 0, -1, 0, -1, 0, 1, 0};
  const std::vector<double> original = still.horizontal;
  correct_baseline_linear(still);
  for (std::size_t i = 0; i < original.size(); ++i) EXPECT_NEAR(still.horizontal[i], original[i], 1e-15);
}

TEST(TableMotion, PulseIsAJumpAndInterpolationIsRightContinuous) {
  const GroundMotion pulse = rectangular_pulse(3.0, 0.5, 1.0);
  EXPECT_EQ(pulse.horizontal_at(0.25), 3.0);
  EXPECT_EQ(pulse.horizontal_at(0.5), 0.0);
  EXPECT_EQ(pulse.horizontal_at(1.2), 0.0);
  EXPECT_EQ(pulse.horizontal_at(-0.1), 0.0);
  const TableMotion table = integrate_table_motion(pulse.time, pulse.horizontal);
  EXPECT_NEAR(table.velocity.back(), 1.5, 1e-14);
  EXPECT_NEAR(table.displacement.back(), 0.5 * 3.0 * 0.25 + 1.5 * 1.0, 1e-14);
}

// Between samples the table state is the exact integral too: a sine's
// closed form at times that are not samples; rest before the start; the
// final velocity carried on after the end; just after a pulse's jump.
TEST(TableMotion, StateBetweenSamplesIsTheExactIntegral) {
  const double amplitude = 2.0, frequency = 1.0, omega = 2.0 * M_PI * frequency;
  const GroundMotion sine = sine_motion(amplitude, frequency, 3.0, 0.0, 1e-3);
  const TableMotion table = integrate_table_motion(sine.time, sine.horizontal);
  for (const double t : {0.0123456, 0.77777, 1.5000333, 2.9994}) {
    const TableState state = table_state_at(table, t);
    // The sine sampled every 1 ms and taken linear between: within 1e-5.
    EXPECT_NEAR(state.acceleration, amplitude * std::sin(omega * t), 1e-4);
    EXPECT_NEAR(state.velocity, amplitude / omega * (1.0 - std::cos(omega * t)), 1e-5);
    EXPECT_NEAR(state.displacement, amplitude / omega * (t - std::sin(omega * t) / omega), 1e-5);
  }
  // A signal that is linear between samples is integrated exactly: a = 4t.
  const TableMotion ramp = integrate_table_motion({0.0, 0.3, 0.7, 1.0}, {0.0, 1.2, 2.8, 4.0});
  for (const double t : {0.1, 0.45, 0.9999}) {
    const TableState state = table_state_at(ramp, t);
    EXPECT_NEAR(state.acceleration, 4.0 * t, 1e-14);
    EXPECT_NEAR(state.velocity, 2.0 * t * t, 1e-14);
    EXPECT_NEAR(state.displacement, 2.0 * t * t * t / 3.0, 1e-14);
  }
  for (std::size_t i = 0; i < table.time.size(); i += 333) {
    const TableState at_sample = table_state_at(table, table.time[i]);
    EXPECT_NEAR(at_sample.velocity, table.velocity[i], 1e-15);
    EXPECT_NEAR(at_sample.displacement, table.displacement[i], 1e-15);
  }
  const TableState before = table_state_at(table, -0.5);
  EXPECT_EQ(before.acceleration, 0.0);
  EXPECT_EQ(before.displacement, 0.0);
  const TableState after = table_state_at(table, 4.0);
  EXPECT_EQ(after.acceleration, 0.0);
  EXPECT_NEAR(after.velocity, table.velocity.back(), 1e-15);
  EXPECT_NEAR(after.displacement, table.displacement.back() + table.velocity.back() * 1.0, 1e-12);

  const GroundMotion pulse = rectangular_pulse(3.0, 0.5, 1.0);
  const TableMotion pulse_table = integrate_table_motion(pulse.time, pulse.horizontal);
  EXPECT_EQ(table_state_at(pulse_table, 0.5).acceleration, 0.0);
  EXPECT_NEAR(table_state_at(pulse_table, 0.25).displacement, 0.5 * 3.0 * 0.0625, 1e-15);
  EXPECT_NEAR(table_state_at(pulse_table, 0.75).displacement, 0.375 + 1.5 * 0.25, 1e-14);
}

// A minimal case with an [earthquake] table (line 12 on).
std::string earthquake_case(const std::string& earthquake) {
  return R"([[materials]]
name = "soil"
unit_weight = 20.0
cohesion = 10.0
friction_angle = 30.0
[geometry]
surface = [[0.0, 0.0], [20.0, 0.0], [30.0, 10.0], [60.0, 10.0]]
base = -10.0
[[geometry.layers]]
material = "soil"

[earthquake]
)" + earthquake;
}

fs::path write_record(const std::string& name, const std::string& text) {
  const fs::path folder = slopelab::testing::fresh_folder("ground_motion");
  std::ofstream(folder / name) << text;
  return folder / name;
}

TEST(EarthquakeTable, RecordInGIsConvertedScaledAndCorrected) {
  const fs::path record = write_record("motion.csv", "t,a\n0,0\n0.5,0.2\n1.0,-0.1\n1.5,0\n");
  const fs::path case_path = record.parent_path() / "case.toml";
  std::ofstream(case_path) << earthquake_case("record = \"motion.csv\"\nunits = \"g\"\ntarget_peak = 0.4\n");
  const Case read = read_case(case_path.string());
  ASSERT_TRUE(read.earthquake);
  const EarthquakeSettings& quake = *read.earthquake;
  EXPECT_EQ(quake.source, EarthquakeSettings::Source::record);
  EXPECT_DOUBLE_EQ(quake.scale, 2.0);
  EXPECT_NEAR(quake.motion.horizontal[1], 0.4 * standard_gravity, 1e-12);
  EXPECT_NEAR(quake.motion.horizontal[2], -0.2 * standard_gravity, 1e-12);
  EXPECT_EQ(quake.motion.baseline_correction, "none");
  EXPECT_NE(quake.motion.description.find("motion.csv (4 samples, g"), std::string::npos) << quake.motion.description;
}

TEST(EarthquakeTable, SyntheticMotions) {
  const Case sine = read_case_text(earthquake_case("sine = { amplitude = 0.25, frequency = 2.0, cycles = 8, ramp_cycles = 2 }\nbaseline_correction = \"linear\"\n"), "case.toml");
  ASSERT_TRUE(sine.earthquake);
  EXPECT_EQ(sine.earthquake->source, EarthquakeSettings::Source::sine);
  EXPECT_DOUBLE_EQ(sine.earthquake->motion.time.back(), 4.0);
  EXPECT_EQ(sine.earthquake->motion.baseline_correction, "linear");
  const Case pulse = read_case_text(earthquake_case("pulse = { amplitude = 0.3, duration = 0.2 }\n"), "case.toml");
  ASSERT_TRUE(pulse.earthquake);
  EXPECT_DOUBLE_EQ(pulse.earthquake->motion.peak_horizontal(), 0.3 * standard_gravity);
}

TEST(EarthquakeTable, ErrorsNameFileLineAndKey) {
  auto errors = case_errors(earthquake_case("sine = { amplitude = 0.2, frequency = 1.0, cycles = 3 }\npulse = { amplitude = 0.3, duration = 0.2 }\n"));
  ASSERT_EQ(errors.size(), 1u);
  expect_case_message(errors[0], 12, "earthquake", "2 ground motions given (expected exactly one of record, sine or pulse)");

  errors = case_errors(earthquake_case("record = \"motion.csv\"\n"));
  ASSERT_FALSE(errors.empty());
  expect_case_message(errors[0], 13, "earthquake.record", "a record needs its units");

  errors = case_errors(earthquake_case("pulse = { amplitude = 0.3, duration = 0.2 }\nunits = \"g\"\n"));
  ASSERT_EQ(errors.size(), 1u);
  expect_case_message(errors[0], 14, "earthquake.units", "units are those of a record file");

  errors = case_errors(earthquake_case("pulse = { amplitude = 0.3, duration = 0.2 }\nscale = 2.0\ntarget_peak = 0.1\n"));
  ASSERT_EQ(errors.size(), 1u);
  expect_case_message(errors[0], 15, "earthquake.target_peak", "both scale and target_peak");

  errors = case_errors(earthquake_case("record = \"motion.csv\"\nunits = \"cm/s2\"\n"));
  ASSERT_FALSE(errors.empty());
  expect_case_message(errors[0], 14, "earthquake.units", "cm/s2");

  errors = case_errors(earthquake_case("sine = { amplitude = 0.2, frequency = 1.0, cycles = 3, ramp_cycles = 2 }\n"));
  ASSERT_EQ(errors.size(), 1u);
  expect_case_message(errors[0], 13, "earthquake.sine.ramp_cycles", "expected ramp_cycles <= cycles / 2");

  errors = case_errors(earthquake_case("sine = { amplitude = 0.2, frequency = 10.0, cycles = 3, time_step = 0.01 }\n"));
  ASSERT_EQ(errors.size(), 1u);
  expect_case_message(errors[0], 13, "earthquake.sine.time_step", "fewer than 20 times");

  errors = case_errors(earthquake_case("sine = { amplitude = 0.2, frequency = 1.0, cycles = 1e9, time_step = 0.01 }\n"));
  ASSERT_EQ(errors.size(), 1u);
  expect_case_message(errors[0], 13, "earthquake.sine.time_step", "the sine would have 1e+11 samples");

  errors = case_errors(earthquake_case("pulse = { amplitude = -0.3, duration = 0.2 }\n"));
  ASSERT_EQ(errors.size(), 1u);
  expect_case_message(errors[0], 13, "earthquake.pulse.amplitude", "");
}

// The shaking table's [seismic] keys: their defaults, and each value out of
// its range named by its key and line.
TEST(SeismicTable, ShakingTableKeysHaveDefaultsAndRangeErrors) {
  const std::string motion = "sine = { amplitude = 0.2, frequency = 1.0, cycles = 3 }\n[seismic]\n";
  const Case defaults = read_case_text(earthquake_case(motion), "case.toml");
  ASSERT_TRUE(defaults.seismic);
  EXPECT_DOUBLE_EQ(defaults.seismic->sph_after_time, 1.0);
  EXPECT_DOUBLE_EQ(defaults.seismic->failure_interval, 1.0);
  EXPECT_DOUBLE_EQ(defaults.seismic->failure_strain, 0.02);
  EXPECT_TRUE(defaults.seismic->sensors.empty());

  struct BadValue {
    std::string text;
    int line;
    std::string key, fragment;
  };
  const std::vector<BadValue> bad_values{
      {"sph_after_time = -0.5\n", 15, "seismic.sph_after_time", "expected"},
      {"sph_after_time = 150.0\n", 15, "seismic.sph_after_time", "expected"},
      {"failure_interval = 0.0\n", 15, "seismic.failure_interval", "expected"},
      {"failure_strain = 0.0\n", 15, "seismic.failure_strain", "expected"},
      {"failure_strain = \"large\"\n", 15, "seismic.failure_strain", "expected"},
      {"[[seismic.sensors]]\nname = \"crest\"\nx = 25.0\ny = 5.0\ndirection = \"up\"\n", 19,
       "seismic.sensors[0].direction", "expected one of horizontal, vertical"},
      {"[[seismic.sensors]]\nname = \"crest\"\ny = 5.0\n", 15, "seismic.sensors[0].x", "missing required key"},
  };
  for (const BadValue& bad : bad_values) {
    const auto errors = case_errors(earthquake_case(motion + bad.text));
    ASSERT_EQ(errors.size(), 1u) << bad.text;
    expect_case_message(errors[0], bad.line, bad.key, bad.fragment);
  }
}

TEST(EarthquakeTable, ABadRecordIsReportedWithTheRecordsOwnLines) {
  const fs::path record = write_record("bad.csv", "time,a\n0,0\n0.01,0.1\n0.01,0.2\n");
  const fs::path case_path = record.parent_path() / "case.toml";
  std::ofstream(case_path) << earthquake_case("record = \"bad.csv\"\nunits = \"m/s2\"\n");
  try {
    read_case(case_path.string());
    FAIL() << "accepted a record with a repeated time";
  } catch (const CaseError& error) {
    ASSERT_EQ(error.messages().size(), 2u) << error.what();
    EXPECT_NE(error.messages()[0].find("case.toml:13:"), std::string::npos) << error.messages()[0];
    EXPECT_NE(error.messages()[0].find("earthquake.record: the record"), std::string::npos);
    EXPECT_EQ(error.messages()[1], (record.parent_path() / "bad.csv").string() +
                                       ":4:1: column 1 (time): 0.01 s does not follow 0.01 s on the line before "
                                       "(expected strictly increasing times)");
  }
}

}  // namespace
}  // namespace slopelab::core
