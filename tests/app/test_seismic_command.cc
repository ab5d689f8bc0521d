// `slopelab seismic`: the files it writes, what it reports, and its input
// errors (exit 2 with the record's own file, line and column).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "../test_support.h"

namespace fs = std::filesystem;
using namespace slopelab::testing;

namespace {

const std::string source_dir = SLOPELAB_SOURCE_DIR;

// The pulse verification case, whose closed form is in its header.
TEST(SeismicCommand, PulseCaseWritesItsResults) {
  const fs::path out = fresh_folder("seismic_pulse");
  const auto run = run_slopelab("seismic " + source_dir + "/benchmarks/verification/newmark-wedge-pulse/case.toml -q -o " +
                                out.string());
  ASSERT_EQ(run.status, 0) << run.output;
  for (const char* file : {"summary.json", "motion.csv", "yield_trials.csv", "newmark_janbu_as-recorded.csv"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["status"], "completed");
  const auto& seismic = summary["seismic"];
  EXPECT_EQ(seismic["sliding_direction"], "-x");
  EXPECT_EQ(seismic["earthquake"]["integration"], "exact integration of the acceleration taken linear between samples");
  const auto& janbu = seismic["methods"].at(0);
  EXPECT_EQ(janbu["status"], "found");
  EXPECT_NEAR(janbu["yield_coefficient"].get<double>(), 0.0463412, 1e-4);
  EXPECT_NEAR(janbu["newmark"]["governing_displacement_m"].get<double>(), 0.960354, 0.005 * 0.960354);
  EXPECT_TRUE(janbu["jibson_2007"]["displacement_m"].is_number());
}

// The reversed record pushes the wedge into the slope: no sliding.
TEST(SeismicCommand, BothPolaritiesAreIntegrated) {
  const fs::path out = fresh_folder("seismic_polarity");
  std::ifstream in(source_dir + "/benchmarks/verification/newmark-wedge-pulse/case.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("polarity = \"as-recorded\""), 24, "polarity = \"both\"");
  std::ofstream(out / "case.toml") << text;
  const auto run = run_slopelab("seismic " + (out / "case.toml").string() + " --json -q -o " + out.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const auto summary = nlohmann::json::parse(run.output);
  const auto& newmark = summary["seismic"]["methods"][0]["newmark"];
  EXPECT_GT(newmark["as-recorded"]["displacement_m"].get<double>(), 0.9);
  EXPECT_EQ(newmark["reversed"]["displacement_m"].get<double>(), 0.0);
  EXPECT_EQ(newmark["governing_displacement_m"], newmark["as-recorded"]["displacement_m"]);
}

TEST(SeismicCommand, BadRecordIsAnInputErrorNamingItsLine) {
  const fs::path out = fresh_folder("seismic_bad_record");
  std::ifstream in(source_dir + "/benchmarks/verification/newmark-wedge-pulse/case.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("pulse = {"), text.size(), "record = \"motion.csv\"\nunits = \"g\"\n");
  std::ofstream(out / "case.toml") << text;
  std::ofstream(out / "motion.csv") << "time,a\n0.0,0.1\n0.01,0.2\n0.02,NaN\n";
  const auto run = run_slopelab("seismic " + (out / "case.toml").string() + " -q -o " + (out / "results").string(), true);
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find((out / "motion.csv").string() + ":4:6: column 2 (horizontal acceleration): 'NaN' is not a finite number"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out / "results" / "summary.json"));
}

// The GEOMATE shaking-table benchmark, coarse (dx 4 cm) and shaken by a
// short sine instead of its 14 s record.
std::string coarse_shaking_case(const std::string& earthquake) {
  std::string text = read_text(source_dir + "/benchmarks/shaking-table/geomate-masa-slope-psi0.toml");
  text.replace(text.find("dx = 0.01"), 9, "dx = 0.04");
  const std::size_t begin = text.find("[earthquake]"), end = text.find("[seismic]");
  text.replace(begin, end - begin, earthquake);
  return text;
}

TEST(SeismicCommand, SphShakingTableWritesItsResults) {
  const fs::path out = fresh_folder("seismic_sph");
  std::ofstream(out / "case.toml") << coarse_shaking_case(
      "[earthquake]\nsine = { amplitude = 0.4, frequency = 5.0, cycles = 4, ramp_cycles = 1 }\n"
      "baseline_correction = \"linear\"\n\n");
  const auto run = run_slopelab("seismic " + (out / "case.toml").string() + " --solver sph -q -o " + out.string());
  ASSERT_EQ(run.status, 0) << run.output;
  for (const char* file : {"summary.json", "history.csv", "sensors.csv", "failure_bands.csv", "band_strain.csv",
                           "particles.csv", "snapshots/particles.xdmf", "checkpoint.bin"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["solver"], "sph");
  const auto& shaking = summary["shaking_table"];
  EXPECT_EQ(shaking["sensors"].size(), 7u);
  EXPECT_EQ(shaking["sensors"][3]["name"], "SV1");
  EXPECT_EQ(shaking["motion"]["integration"], "exact integration of the acceleration taken linear between samples");
  EXPECT_GT(shaking["crest_settlement"].get<double>(), 0.0);
  const std::string sensors = read_text(out / "sensors.csv");
  EXPECT_EQ(sensors.rfind("time_s,SH1 horizontal (m),", 0), 0u) << sensors.substr(0, 80);
}

TEST(SeismicCommand, SphShakingTableNeedsAMotionAndDrySoil) {
  const fs::path out = fresh_folder("seismic_sph_errors");
  std::ofstream(out / "no_motion.toml") << coarse_shaking_case("");
  auto run = run_slopelab("seismic " + (out / "no_motion.toml").string() + " --solver sph -q -o " + out.string(), true);
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("earthquake: missing required table for `slopelab seismic --solver sph`"),
            std::string::npos)
      << run.output;
  std::ofstream(out / "wet.toml") << coarse_shaking_case(
      "[earthquake]\nsine = { amplitude = 0.4, frequency = 5.0, cycles = 4 }\n\n"
      "[water]\nru = 0.2\n\n");
  run = run_slopelab("seismic " + (out / "wet.toml").string() + " --solver sph -q -o " + out.string(), true);
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("water: the SPH shaking table runs dry soil"), std::string::npos) << run.output;
}

// `compare --solvers lem,sph` on a case with a motion: k_y and Newmark per
// method, and the SPH shaking table's crest displacement beside them.
TEST(SeismicCommand, CompareShowsTheShakingTableBesideNewmark) {
  const fs::path out = fresh_folder("seismic_compare_sph");
  std::ofstream(out / "case.toml") << coarse_shaking_case(
      "[earthquake]\nsine = { amplitude = 0.4, frequency = 5.0, cycles = 4, ramp_cycles = 1 }\n"
      "baseline_correction = \"linear\"\n\n"
      "[lem]\nmethods = [\"bishop\"]\n[lem.search]\n"
      "grid = { x = [0.3, 1.3], y = [0.55, 1.6], nx = 8, ny = 8, radii = 8 }\n\n");
  const auto run = run_slopelab("compare " + (out / "case.toml").string() + " --solvers lem,sph --json -q -o " +
                                out.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const auto printed = nlohmann::json::parse(run.output);
  ASSERT_TRUE(printed.contains("shaking_table")) << run.output.substr(0, 400);
  EXPECT_GT(printed["shaking_table"]["crest_displacement"].get<double>(), 0.0);
  EXPECT_TRUE(printed["seismic"]["methods"][0]["yield_coefficient"].is_number());
  const std::string html = read_text(out / "compare.html");
  EXPECT_NE(html.find("SPH shaking table (the same motion moving base and walls)"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "sph-shaking" / "summary.json"));
}

TEST(SeismicCommand, NeedsALemTable) {
  const auto run = run_slopelab("seismic " + source_dir + "/benchmarks/verification/dupuit-dam/case.toml -q -o " +
                                fresh_folder("seismic_no_lem").string(), true);
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("lem: missing required table for `slopelab seismic`"), std::string::npos) << run.output;
}

}  // namespace

namespace {

// `compare` puts k_y and Newmark beside the FOS of every method.
TEST(SeismicCommand, CompareShowsTheYieldCoefficientAndNewmark) {
  const fs::path out = fresh_folder("seismic_compare");
  const auto run = run_slopelab("compare " + source_dir +
                                "/benchmarks/verification/newmark-wedge-sine/case.toml --solvers lem --json -q -o " +
                                out.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const auto printed = nlohmann::json::parse(run.output);
  ASSERT_TRUE(printed.contains("seismic"));
  const auto& janbu = printed["seismic"]["methods"].at(0);
  EXPECT_NEAR(janbu["yield_coefficient"].get<double>(), 0.0463412, 1e-4);
  EXPECT_NEAR(janbu["newmark"]["governing_displacement_m"].get<double>(), 0.135446, 0.005 * 0.135446);
  const std::string html = read_text(out / "compare.html");
  EXPECT_NE(html.find("<h2>Seismic (limit equilibrium)</h2>"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "seismic" / "newmark_janbu_as-recorded.csv"));
}

}  // namespace
