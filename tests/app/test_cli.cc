// The command line as users and other tools meet it: exit statuses, the
// error format, `--json` output shape (a public interface: tools outside the project read
// it), files.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>

#include "../test_support.h"
#include "coupling/verification_report.h"

using namespace slopelab::testing;
namespace fs = std::filesystem;

namespace {
const std::string example = std::string(SLOPELAB_SOURCE_DIR) + "/examples/acads-1a.toml";

fs::path write_case(const std::string& name, const std::string& text) {
  const fs::path path = fresh_folder("cli_" + name) / "case.toml";
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(Cli, VersionAndHelp) {
  const auto version = run_slopelab("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.output.find("slopelab 0."), std::string::npos);
  EXPECT_NE(version.output.find("deal.II 9.4"), std::string::npos);
  const auto help = run_slopelab("--help");
  EXPECT_EQ(help.status, 0);
  // The top-level help comes from slopelab-full, which knows every command.
  for (const char* command : {"check", "lem", "runout", "seismic", "srm", "footing", "study", "compare", "seepage",
                              "verify", "schema"})
    EXPECT_NE(help.output.find(command), std::string::npos) << command;
}

namespace {

// The shared libraries the dynamic loader brings in for `executable`, one
// per line (ld.so lists them instead of running the program).
std::string loaded_libraries(const fs::path& executable) {
  return run_shell("LD_TRACE_LOADED_OBJECTS=1 " + executable.string()).output;
}

}  // namespace

// `slopelab` starts without deal.II, PETSc, Trilinos or p4est (their
// loading was most of the start-up time); slopelab-full, beside it, has them.
TEST(Cli, TheLeanExecutableLoadsNoFiniteElementLibrary) {
  const fs::path lean = SLOPELAB_EXECUTABLE;
  const std::string lean_libraries = loaded_libraries(lean);
  const std::string full_libraries = loaded_libraries(lean.parent_path() / "slopelab-full");
  ASSERT_NE(lean_libraries.find("libc.so"), std::string::npos) << lean_libraries;
  for (const char* library : {"libdeal.ii", "libpetsc", "libtrilinos_", "libp4est", "libmpi_cxx"}) {
    EXPECT_EQ(lean_libraries.find(library), std::string::npos) << library << " in\n" << lean_libraries;
    EXPECT_NE(full_libraries.find(library), std::string::npos) << library << " not in\n" << full_libraries;
  }
}

// A lem case whose water comes from the FE seepage analysis runs whole: the
// lean executable hands it to slopelab-full before writing anything. The
// steady water table (from 16 m on the left to the toe's 10 m) lowers the
// FOS of the dry slope.
TEST(Cli, ALemCaseFedBySeepageRunsItsSeepageAnalysis) {
  const std::string section = R"(
[[materials]]
name = "soil"
unit_weight = 20.0
cohesion = 10.0
friction_angle = 30.0
hydraulic_conductivity = 1.0e-5
van_genuchten = { alpha = 0.5, n = 1.6, theta_r = 0.05, theta_s = 0.45 }

[geometry]
surface = [[0.0, 20.0], [10.0, 20.0], [30.0, 10.0], [45.0, 10.0]]
base = 0.0
[[geometry.layers]]
material = "soil"

[lem]
methods = ["bishop"]
[lem.search]
grid = { x = [15.0, 35.0], y = [22.0, 40.0], nx = 5, ny = 5, radii = 5 }
)";
  const std::string seepage = R"(
[water]
source = "seepage"

[seepage]
mesh_size = 2.0
initial = "steady"
end_time = 3600.0
output_interval = 3600.0

[[seepage.boundaries]]
part = "left"
y = [0.0, 16.0]
type = "head"
head = 16.0

[[seepage.boundaries]]
part = "right"
y = [0.0, 10.0]
type = "head"
head = 10.0
)";
  auto bishop_fos = [](const fs::path& case_path) {
    const fs::path folder = case_path.parent_path() / "out";
    const auto run = run_slopelab("lem " + case_path.string() + " -q -o " + folder.string(), true);
    EXPECT_EQ(run.status, 0) << run.output;
    const auto summary = nlohmann::json::parse(read_text(folder / "summary.json"));
    return summary["lem"]["results"][0]["fos"].get<double>();
  };
  const double dry = bishop_fos(write_case("lem_dry", section));
  const double wet = bishop_fos(write_case("lem_seepage", section + seepage));
  EXPECT_GT(dry, 1.0);
  EXPECT_LT(wet, dry - 0.05) << "dry " << dry << ", with the seepage's pore pressures " << wet;
}

// A full disk during a runout: one message naming the file that could not
// be written, exit status 1 (no crash, no HDF5 diagnostics), the snapshots
// written before it intact. Needs a 200 KB tmpfs, so root (skipped else).
TEST(Cli, AFullDiskEndsARunWithOneMessageAndTheEarlierFilesIntact) {
  const fs::path disk = fresh_folder("cli_full_disk");
  if (std::system(("mount -t tmpfs -o size=200k tmpfs " + disk.string() + " 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs (needs root)";
  // The a = 1 column at 5 mm (400 particles): its first snapshot fits in the 200 KB, later ones do not.
  std::string column = read_text(std::string(SLOPELAB_SOURCE_DIR) + "/benchmarks/verification/sph-column-collapse-a1/case.toml");
  column.replace(column.find("dx = 0.0025"), 11, "dx = 0.005");
  const auto run = run_slopelab("runout " + write_case("full_disk_column", column).string() + " -q -o " + (disk / "out").string(), true);
  const fs::path first = disk / "out" / "snapshots" / "particles_00000.h5";
  std::string signature(8, '\0');
  std::ifstream(first, std::ios::binary).read(signature.data(), 8);
  const bool xdmf_exists = fs::exists(disk / "out" / "snapshots" / "particles.xdmf");
  EXPECT_EQ(std::system(("umount " + disk.string()).c_str()), 0);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("No space left on device"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("HDF5-DIAG"), std::string::npos) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  EXPECT_EQ(signature, std::string("\x89HDF\r\n\x1a\n", 8));
  EXPECT_TRUE(xdmf_exists);
}

TEST(Cli, CheckAcceptsTheExampleAndDescribesIt) {
  const auto check = run_slopelab("check " + example);
  EXPECT_EQ(check.status, 0);
  EXPECT_NE(check.output.find("clay"), std::string::npos);
  EXPECT_NE(check.output.find("analyses  lem"), std::string::npos);
}

TEST(Cli, BadInputExitsWithStatus2AndAPreciseMessage) {
  std::string text = read_text(example);
  text.replace(text.find("friction_angle = 19.6"), 21, "friction_angle = 95.0");
  const fs::path path = write_case("bad", text);
  for (const char* command : {"check", "lem"}) {
    const auto run = run_slopelab(std::string(command) + " " + path.string(), true);
    EXPECT_EQ(run.status, 2) << command;
    EXPECT_TRUE(std::regex_search(run.output, std::regex(path.string() +
                                                         R"(:10:\d+: materials\[0\]\.friction_angle: 95 is out of range)")))
        << run.output;
  }
  EXPECT_EQ(run_slopelab("lem /nonexistent/case.toml").status, 2);
  EXPECT_EQ(run_slopelab("lem").status, 2);          // missing argument
  EXPECT_EQ(run_slopelab("frobnicate x").status, 2);  // unknown command
}

// The example has strength but no stiffness: srm and footing name every
// missing key of every layer, with its line, before any work (status 2).
TEST(Cli, ElastoplasticAnalysesNameTheMissingStiffnessKeys) {
  const fs::path path = write_case("no_stiffness", read_text(example) + "\n[srm]\n\n[footing]\nwidth = 2.0\nsettlement = 0.1\n");
  for (const std::string command : {"srm --solver fem", "footing --solver fem", "footing --solver sph"}) {
    const auto run = run_slopelab(command + " " + path.string(), true);
    EXPECT_EQ(run.status, 2) << command;
    for (const char* key : {"youngs_modulus", "poisson_ratio"})
      EXPECT_NE(run.output.find(path.string() + ":6:1: materials." + key + ": missing key for material 'clay', needed by `slopelab " +
                                command + "`"),
                std::string::npos)
          << command << ": " << run.output;
  }
}

// A killed FE footing run leaves the load–settlement curve it had reached:
// footing_curve.csv is rewritten (atomically) after every settlement step.
// The run is killed (SIGKILL: no handler can tidy up) once the file holds a
// few steps; the file must then parse, start at s = 0 under no load and
// carry the prescribed settlements in order, with pressures that rise and
// stay below the Prandtl limit (2 + π) c_u.
TEST(Cli, AKilledFootingRunLeavesTheCurveItReached) {
  std::string text = read_text(std::string(SLOPELAB_SOURCE_DIR) + "/benchmarks/verification/footing-prandtl-undrained/case.toml");
  text.replace(text.find("steps = 40"), 10, "steps = 400");
  text.replace(text.find("mesh_size = 1.5"), 15, "mesh_size = 2.0");
  const fs::path path = write_case("killed_footing", text);
  const fs::path out = path.parent_path() / "out";
  const fs::path curve_file = out / "footing_curve.csv";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(SLOPELAB_EXECUTABLE, SLOPELAB_EXECUTABLE, "footing", path.c_str(), "--solver", "fem", "--quiet", "-o",
          out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto count_lines = [&] {
    std::ifstream file(curve_file);
    std::string line;
    int lines = 0;
    while (std::getline(file, line)) ++lines;
    return lines;
  };
  int status = 0;
  bool ended_early = false;
  for (int poll = 0; poll < 6000 && count_lines() < 6; ++poll) {  // up to 60 s
    if (waitpid(child, &status, WNOHANG) == child) {
      ended_early = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!ended_early) {
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
  }
  ASSERT_FALSE(ended_early) << "the run ended (status " << status << ") before it could be killed";
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(out / "summary.json"));  // written only at the end
  std::ifstream file(curve_file);
  std::string line;
  ASSERT_TRUE(std::getline(file, line));
  EXPECT_EQ(line.rfind("settlement_m,settlement_over_width,pressure_kPa", 0), 0u) << line;
  std::vector<std::pair<double, double>> rows;
  while (std::getline(file, line)) {
    std::istringstream row(line);
    double settlement = 0.0, ratio = 0.0, pressure = 0.0;
    char comma = 0;
    ASSERT_TRUE(row >> settlement >> comma >> ratio >> comma >> pressure) << line;
    rows.push_back({settlement, pressure});
  }
  ASSERT_GE(rows.size(), 5u);
  const double prandtl = (2.0 + M_PI) * 100.0;  // kPa, c_u = 100 kPa
  EXPECT_EQ(rows[0].first, 0.0);
  EXPECT_NEAR(rows[0].second, 0.0, 1e-9);  // no surcharge: no load before the footing moves
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_NEAR(rows[k].first, 0.1 * k / 400, 1e-12) << "row " << k;
    EXPECT_GT(rows[k].second, rows[k - 1].second) << "row " << k;
    EXPECT_LT(rows[k].second, 1.05 * prandtl) << "row " << k;
  }
}

TEST(Cli, LemJsonHasThePublicShapeAndFilesAreWritten) {
  const fs::path out = fresh_folder("cli_lem");
  const auto run = run_slopelab("lem " + example + " --json -o " + out.string());
  ASSERT_EQ(run.status, 0);
  const auto json = nlohmann::json::parse(run.output);
  const auto& lem = json.at("lem");
  EXPECT_GT(lem.at("circles_evaluated").get<long>(), 1000);
  EXPECT_GE(lem.at("elapsed_s").get<double>(), 0.0);
  ASSERT_EQ(lem.at("results").size(), 5u);
  for (const auto& result : lem["results"]) {
    EXPECT_TRUE(result.at("method").is_string());
    EXPECT_GT(result.at("fos").get<double>(), 0.5);
    for (const char* key : {"x", "y", "r"}) EXPECT_TRUE(result.at("circle").at(key).is_number());
    EXPECT_EQ(result.at("entry").size(), 2u);
    EXPECT_EQ(result.at("exit").size(), 2u);
    // Entry on the crest side (right), exit at the toe (left) for this slope.
    EXPECT_GT(result["entry"][0].get<double>(), result["exit"][0].get<double>());
  }
  for (const char* file : {"summary.json", "slices.csv", "grid.csv", "slices_spencer.csv"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(summary["input"]["materials"][0]["name"], "clay");
  const std::string slices = read_text(out / "slices.csv");
  EXPECT_EQ(std::count(slices.begin(), slices.end(), '\n'), 51);
}

TEST(Cli, NoAdmissibleCircleIsAnInputErrorNamingTheSearch) {
  std::string text = read_text(example);
  const auto grid = text.find("grid = ");
  text.replace(grid, text.find('\n', grid) - grid, "circle = { x = 40.0, y = 80.0, r = 5.0 }");
  const auto run = run_slopelab("lem " + write_case("noadmissible", text).string() + " -q", true);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find(":24:1: lem.search.circle: no admissible circle"), std::string::npos) << run.output;
}

TEST(Cli, VerifyQuickSuiteWritesThePublicReport) {
  const fs::path out = fresh_folder("cli_verify");
  const auto run = run_slopelab("verify --suite quick -q -o " + out.string());
  EXPECT_EQ(run.status, 0);
  const auto report = nlohmann::json::parse(read_text(out / "verification.json"));
  EXPECT_EQ(report.at("suite"), "quick");
  ASSERT_GE(report.at("cases").size(), 10u);
  for (const auto& row : report["cases"]) {
    for (const char* key : {"case", "solver", "method", "quantity", "value", "reference", "tolerance",
                            "relative_error", "pass", "source", "elapsed_s"})
      EXPECT_TRUE(row.contains(key)) << key;
    EXPECT_TRUE(row["solver"] == "lem" || row["solver"] == "fem" || row["solver"] == "sph");
  }
  EXPECT_TRUE(fs::exists(out / "verification.html"));
}

// The report's numbers: fixed decimals, but never a value that is not zero
// shown as zero.
TEST(Cli, VerificationReportNumbersKeepTwoSignificantDigits) {
  using slopelab::coupling::report_number;
  EXPECT_EQ(report_number(0.015258, 4), "0.0153");
  EXPECT_EQ(report_number(0.0010, 4), "0.0010");
  EXPECT_EQ(report_number(2.2508e-5, 4), "2.251e-05");
  EXPECT_EQ(report_number(-2.2508e-5, 4), "-2.251e-05");
  EXPECT_EQ(report_number(0.0, 4), "0.0000");
  EXPECT_EQ(report_number(nlohmann::json(), 4), "–");
}

TEST(Cli, VerifyFailsWhenACheckFails) {
  // A copy of one case with a reference the LEM cannot meet.
  const fs::path cases = fresh_folder("cli_verify_cases");
  fs::create_directories(cases / "wrong");
  fs::copy_file(fs::path(SLOPELAB_SOURCE_DIR) / "benchmarks/verification/acads-1a/case.toml",
                cases / "wrong" / "case.toml");
  std::ofstream(cases / "wrong" / "reference.json")
      << R"({"case": "wrong", "checks": [{"solver": "lem", "method": "bishop", "quantity": "fos",
            "value": 1.5, "tolerance": 0.02, "source": "deliberately wrong"}]})";
  const fs::path out = fresh_folder("cli_verify_wrong");
  const auto run = run_slopelab("verify -q --cases " + cases.string() + " -o " + out.string());
  EXPECT_EQ(run.status, 1);
  const auto report = nlohmann::json::parse(read_text(out / "verification.json"));
  ASSERT_EQ(report["cases"].size(), 1u);
  EXPECT_FALSE(report["cases"][0]["pass"].get<bool>());
  EXPECT_NEAR(report["cases"][0]["relative_error"].get<double>(), 0.9855 / 1.5 - 1.0, 1e-3);
}

// User-provided text reaches the reports as text, never as markup: a title
// and a published source with a script, quotes, a comma and a newline.
TEST(Cli, UserTextInTheReportsIsEscaped) {
  const std::string hostile = "<script>alert(\"x\")</script>, 'q' & a\nb";
  std::string text = read_text(example);
  const std::size_t title = text.find("title = ");
  ASSERT_NE(title, std::string::npos);
  text.replace(title, text.find('\n', title) - title,
               R"(title = "<script>alert(\"x\")</script>, 'q' & a\nb")");
  const fs::path path = write_case("hostile", text);
  const fs::path compare = fresh_folder("cli_hostile_compare");
  ASSERT_EQ(run_slopelab("compare " + path.string() + " -q --solvers lem -o " + compare.string()).status, 0);
  const std::string html = read_text(compare / "compare.html");
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt;, &#39;q&#39; &amp; a"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(read_text(compare / "compare.json"))["title"].get<std::string>(), hostile);

  const fs::path cases = fresh_folder("cli_hostile_cases");
  fs::create_directories(cases / "hostile");
  fs::copy_file(path, cases / "hostile" / "case.toml");
  std::ofstream(cases / "hostile" / "reference.json")
      << R"({"case": "hostile", "checks": [{"solver": "lem", "method": "bishop", "quantity": "fos",
            "value": 0.9855, "tolerance": 0.02, "source": "<img src=x onerror=alert(1)>, \"q\""}]})";
  const fs::path report = fresh_folder("cli_hostile_verify");
  EXPECT_EQ(run_slopelab("verify -q --cases " + cases.string() + " -o " + report.string()).status, 0);
  const std::string verification = read_text(report / "verification.html");
  EXPECT_EQ(verification.find("<img src=x"), std::string::npos);
  EXPECT_NE(verification.find("&lt;img src=x onerror=alert(1)&gt;, &quot;q&quot;"), std::string::npos);
}

TEST(Cli, CompareShowsEveryMethodOnOnePage) {
  const fs::path out = fresh_folder("cli_compare");
  const auto run = run_slopelab("compare " + example + " -q -o " + out.string());
  ASSERT_EQ(run.status, 0);
  const auto summary = nlohmann::json::parse(read_text(out / "compare.json"));
  // The five methods on circles, then Janbu, Spencer and Morgenstern–Price
  // on optimised non-circular surfaces beside them.
  ASSERT_EQ(summary.at("compare").size(), 8u);
  std::map<std::string, double> circle;
  for (const auto& row : summary["compare"]) {
    EXPECT_GT(row.at("fos").get<double>(), 0.9);  // ACADS 1(a): 0.94 (Ordinary) to 0.99
    EXPECT_LT(row.at("fos").get<double>(), 1.05);
    EXPECT_GE(row.at("elapsed_s").get<double>(), 0.0);
    if (row.contains("circle")) circle[row["method"].get<std::string>()] = row["fos"].get<double>();
  }
  for (const auto& row : summary["compare"])
    if (row.contains("surface")) {
      // A polyline can follow the circle: its optimum is not above it.
      const std::string method = row["method"].get<std::string>();
      ASSERT_TRUE(circle.count(method)) << method;
      EXPECT_LE(row["fos"].get<double>(), circle[method] * 1.005) << method;
      EXPECT_NE(row["analysis"].get<std::string>().find("non-circular"), std::string::npos);
    }
  const std::string html = read_text(out / "compare.html");
  EXPECT_NE(html.find("LEM spencer"), std::string::npos);
  if (fs::exists(out / "lem.png")) {
    EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  }
}

TEST(Cli, VerifyRunsOnlyTheChosenCasesAndSolvers) {
  const fs::path out = fresh_folder("cli_verify_filter");
  const auto run = run_slopelab("verify -q --suite quick --case acads-1a --solver lem -o " + out.string());
  EXPECT_EQ(run.status, 0);
  const auto report = nlohmann::json::parse(read_text(out / "verification.json"));
  ASSERT_GE(report.at("cases").size(), 1u);
  for (const auto& row : report["cases"]) {
    EXPECT_EQ(row["case"], "acads-1a");
    EXPECT_EQ(row["solver"], "lem");
  }
  EXPECT_TRUE(report.contains("slopelab_version"));
  // The report groups the checks per case: LEM / FE / SPH columns.
  const std::string markdown = read_text(out / "verification.md");
  EXPECT_NE(markdown.find("## acads-1a"), std::string::npos);
  EXPECT_NE(markdown.find("| method | quantity | reference | LEM | FE | SPH |"), std::string::npos);
  // A case that is not there is an input error naming the ones that are.
  const auto bad = run_slopelab("verify -q --case no-such-case -o " + out.string(), true);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("verify --case no-such-case: not a case of the quick suite"), std::string::npos)
      << bad.output;
  EXPECT_NE(bad.output.find("acads-1a"), std::string::npos);
}

// The per-analysis docs pages carry tables generated from verification.json.
TEST(Cli, VerificationTablesAreWrittenIntoTheMarkedDocsPages) {
  const fs::path folder = fresh_folder("cli_verification_tables");
  std::ofstream(folder / "verification.json") << R"({"suite": "full", "slopelab_version": "0.test", "cases": [
      {"case": "a", "solver": "lem", "method": "bishop", "quantity": "fos", "value": 0.9855,
       "reference": 1.0, "tolerance": 0.03, "relative_error": -0.0145, "pass": true,
       "source": "ACADS", "elapsed_s": 0.1},
      {"case": "b", "solver": "fem", "method": "srm", "quantity": "fos", "value": 1.2,
       "reference": 1.4, "tolerance": 0.03, "relative_error": -0.142857, "pass": false,
       "source": "G&L", "elapsed_s": 60}]})";
  fs::create_directories(folder / "docs");
  std::ofstream(folder / "docs" / "lem.md") << "# LEM\n\ntext\n\n<!-- verification-table solver=lem -->\nold table\n"
                                                "<!-- /verification-table -->\n\nmore text\n";
  std::ofstream(folder / "docs" / "fem.md") << "<!-- verification-table solver=fem method=srm,footing -->\n"
                                                "<!-- /verification-table -->\n";
  const std::string command = "/usr/bin/python3 " + std::string(SLOPELAB_SOURCE_DIR) +
                              "/scripts/update_verification_tables.py " + (folder / "verification.json").string() +
                              " " + (folder / "docs").string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string lem = read_text(folder / "docs" / "lem.md");
  EXPECT_EQ(lem.find("old table"), std::string::npos);
  EXPECT_NE(lem.find("| a | bishop | fos | 0.9855 | 1.0000 | -1.45 % | 3.0 % | yes |"), std::string::npos) << lem;
  EXPECT_EQ(lem.find("| b |"), std::string::npos);  // the FE check is not on the LEM page
  EXPECT_NE(lem.find("more text"), std::string::npos);
  const std::string fem = read_text(folder / "docs" / "fem.md");
  EXPECT_NE(fem.find("| b | srm | fos | 1.2000 | 1.4000 | -14.29 % | 3.0 % | **no** |"), std::string::npos) << fem;
  // Run twice: the same page (the markers survive).
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(read_text(folder / "docs" / "lem.md"), lem);
}
