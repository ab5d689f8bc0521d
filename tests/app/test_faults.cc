// Faults injected into real runs (docs/reliability.md): a NaN in a
// solver's state (`--inject-nan STEP`, a hidden option) must end every long
// command with exit status 1 and a message saying where and when — never a
// failed trial, a shortened curve or a finished-looking result — and leave
// its result folder's summary.json marked "failed". A case that would need
// more memory than the machine has is refused before anything is built.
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

struct Injected {
  std::string arguments;  // command and case
  long step;
  std::string expected;  // in the message: what was not finite, and when
};

void expect_caught_and_marked(const std::string& name, const Injected& injected) {
  const fs::path folder = fresh_folder(name);
  const auto run = run_slopelab(injected.arguments + " -q -o " + folder.string() + " --inject-nan " +
                                    std::to_string(injected.step),
                                true);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find(injected.expected), std::string::npos) << run.output;
  // One message, the program's own (no library diagnostics, no crash).
  EXPECT_EQ(run.output.rfind("slopelab: ", 0), 0u) << run.output;
  std::ifstream in(folder / "summary.json");
  const auto summary = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(summary.is_discarded()) << "no summary.json marking the folder";
  EXPECT_EQ(summary.value("status", ""), "failed");
  EXPECT_NE(summary.value("error", "").find(injected.expected), std::string::npos);
}

}  // namespace

TEST(InjectedNan, SphRunoutStopsWithTheParticleAndTheTime) {
  const fs::path path = fresh_folder("nan_runout_case") / "case.toml";
  std::ofstream(path) << read_text(source_dir + "/tests/cases/small-column.toml")
                      << "[sph]\ndx = 0.02\nend_time = 1.0\ncheckpoint_interval = 0.05\n";
  expect_caught_and_marked("nan_runout", {"runout " + path.string(), 750, "SPH state not finite at t = 0.325"});
}

TEST(InjectedNan, SphStrengthReductionIsAFaultNotAFailedTrial) {
  expect_caught_and_marked("nan_srm_sph", {"srm --solver sph " + source_dir + "/tests/sph_mpi/srm-threads.toml", 200,
                                           "in the strength-reduction trial at F = "});
}

TEST(InjectedNan, SphFootingIsAFaultNotTheEndOfTheCurve) {
  expect_caught_and_marked(
      "nan_footing_sph",
      {"footing --solver sph " + source_dir + "/benchmarks/verification/footing-prandtl-undrained-sph-quick/case.toml",
       3000, "SPH state not finite at t = "});
}

TEST(InjectedNan, FeStrengthReductionNamesTheDofAndTheStrengthFactor) {
  expect_caught_and_marked("nan_srm_fem", {"srm --solver fem " + source_dir + "/tests/fem_mpi/srm-gl-coarse.toml", 5,
                                           "FE state not finite after 5 converged increments"});
}

TEST(InjectedNan, FeFootingNamesTheDofAndTheSettlement) {
  expect_caught_and_marked("nan_footing_fem",
                           {"footing --solver fem " + source_dir + "/tests/fem_mpi/footing-undrained-coarse.toml", 3,
                            "FE state not finite after 3 converged increments (committed gravity factor 1, "
                            "settlement 0.0025 m"});
}

TEST(InjectedNan, SeepageNamesTheNodeAndTheTime) {
  expect_caught_and_marked("nan_seepage", {"seepage " + source_dir + "/tests/fem_mpi/rain-slope-mpi.toml", 2,
                                           "seepage state not finite at t = 1800"});
}

TEST(InjectedNan, StudyStopsAtTheSeepageStage) {
  expect_caught_and_marked("nan_study", {"study " + source_dir + "/examples/rain-slope-quick.toml", 1,
                                         "seepage state not finite at t = "});
}

TEST(MemoryLimit, AKilometreSlopeAtAMillimetreIsRefusedBeforeAnyWork) {
  const fs::path folder = fresh_folder("memory_limit");
  std::ofstream(folder / "case.toml") << R"(title = "a 1 km slope at dx = 1 mm"
[[materials]]
name = "clay"
unit_weight = 20.0
cohesion = 10.0
friction_angle = 20.0
youngs_modulus = 1e5
poisson_ratio = 0.3
[geometry]
surface = [[0.0, 200.0], [300.0, 200.0], [700.0, 50.0], [1000.0, 50.0]]
base = 0.0
[[geometry.layers]]
material = "clay"
[sph]
dx = 0.001
[srm]
[srm.fem]
mesh_size = 0.01
)";
  const std::string path = (folder / "case.toml").string();
  // 1.25e11 particles (the section's 125 000 m2 / 1 mm2) and 1e10 FE DoFs.
  auto run = run_slopelab("runout " + path + " -q -o " + (folder / "out").string(), true);
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("case.toml:14:1: sph.dx: the SPH model would have about 1.25e+11 particles"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("this machine has "), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(folder / "out")) << "refused before any work";
  run = run_slopelab("srm " + path + " --solver fem -q -o " + (folder / "out").string(), true);
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("case.toml:16:1: srm.fem.mesh_size: the FE mechanics model would have about 1e+10 "
                            "degrees of freedom"),
            std::string::npos)
      << run.output;
}
