// [sph] of the case file: defaults, unit conversion and one test per error
// class the table can raise; each message names the file, line, key path
// and what is allowed ("case.toml:LINE:COL: sph.key: ...").
#include <gtest/gtest.h>

#include <regex>

#include "core/case.h"
#include "../case_error_support.h"

using slopelab::core::CaseError;
using slopelab::core::read_case_text;

namespace {

const char* valid_case = R"([[materials]]
name = "sand"
unit_weight = 20.0
cohesion = 0.0
friction_angle = 30.0
youngs_modulus = 5000.0
poisson_ratio = 0.3

[geometry]
surface = [[0.0, 1.0], [1.0, 1.0], [2.0, 0.1], [4.0, 0.1]]
base = 0.0
[[geometry.layers]]
material = "sand"
)";  // 13 lines

std::vector<std::string> errors_of(const std::string& text) {
  return slopelab::testing::case_errors(text);
}

void expect_error(const std::string& sph_table, int line, const std::string& key,
                  const std::string& fragment) {
  const auto messages = errors_of(std::string(valid_case) + sph_table);
  ASSERT_EQ(messages.size(), 1u) << (messages.empty() ? "" : messages[0]);
  slopelab::testing::expect_case_message(messages.front(), line, key, fragment);
}

}  // namespace

TEST(SphCase, DefaultsAndValues) {
  const auto minimal = read_case_text(std::string(valid_case) + "[sph]\ndx = 0.05\n", "case.toml");
  ASSERT_TRUE(minimal.sph);
  const auto& sph = *minimal.sph;
  EXPECT_EQ(sph.source_line, 14);
  EXPECT_DOUBLE_EQ(sph.dx, 0.05);
  EXPECT_DOUBLE_EQ(sph.smoothing_ratio, 1.2);
  EXPECT_EQ(sph.kernel, "cubic-spline");
  EXPECT_EQ(sph.lattice, "square");
  EXPECT_EQ(sph.model, "drucker-prager");
  EXPECT_DOUBLE_EQ(sph.cfl, 0.4);
  EXPECT_EQ(sph.stress_update, "return-mapping");
  EXPECT_FALSE(sph.sound_speed);
  EXPECT_DOUBLE_EQ(sph.viscosity_alpha, 0.1);
  EXPECT_DOUBLE_EQ(sph.viscosity_beta, 0.0);
  EXPECT_DOUBLE_EQ(sph.stress_epsilon, 0.5);
  EXPECT_DOUBLE_EQ(sph.stress_exponent, 2.55);
  EXPECT_DOUBLE_EQ(sph.gravity, 9.81);
  EXPECT_DOUBLE_EQ(sph.strength_factor, 1.0);
  EXPECT_TRUE(sph.loading_elastic);
  EXPECT_EQ(sph.walls, (std::vector<std::string>{"left", "right"}));
  const auto full = read_case_text(std::string(valid_case) + R"([sph]
dx = 0.02
smoothing_ratio = 1.3
kernel = "wendland-c2"
lattice = "hexagonal"
model = "linear-elastic"
end_time = 3.0
cfl = 0.2
sound_speed = 80.0
max_speed = 20.0
artificial_viscosity = { alpha = 0.2, beta = 0.1 }
artificial_stress = { epsilon = 0.3, n = 4.0 }
gravity = 9.8
gravity_loading = { damping = 0.5, kinetic_energy_tolerance = 1e-3, max_time = 1.0, elastic = false }
kinetic_energy_tolerance = 1e-2
output_interval = 0.05
strength_factor = 1.5
walls = ["left"]
)", "case.toml");
  const auto& s = *full.sph;
  EXPECT_EQ(s.kernel, "wendland-c2");
  EXPECT_EQ(s.lattice, "hexagonal");
  EXPECT_EQ(s.model, "linear-elastic");
  EXPECT_DOUBLE_EQ(*s.sound_speed, 80.0);
  EXPECT_DOUBLE_EQ(*s.max_speed, 20.0);
  EXPECT_DOUBLE_EQ(s.viscosity_beta, 0.1);
  EXPECT_DOUBLE_EQ(s.stress_exponent, 4.0);
  EXPECT_DOUBLE_EQ(s.loading_damping, 0.5);
  EXPECT_FALSE(s.loading_elastic);
  EXPECT_DOUBLE_EQ(s.loading_max_time, 1.0);
  EXPECT_DOUBLE_EQ(s.strength_factor, 1.5);
  EXPECT_EQ(s.walls, (std::vector<std::string>{"left"}));
  EXPECT_NE(std::find(full.configured_analyses().begin(), full.configured_analyses().end(), "sph"),
            full.configured_analyses().end());
}

TEST(SphCase, MissingSpacing) {
  expect_error("[sph]\nend_time = 1.0\n", 14, "sph.dx", "missing required key");
}

TEST(SphCase, NonPositiveSpacing) {
  expect_error("[sph]\ndx = 0.0\n", 15, "sph.dx", "0 < dx m");
}

TEST(SphCase, UnknownKeyWithSuggestion) {
  expect_error("[sph]\ndx = 0.1\nsmothing_ratio = 1.2\n", 16, "sph.smothing_ratio",
               "did you mean 'smoothing_ratio'?");
}

TEST(SphCase, UnknownKernel) {
  expect_error("[sph]\ndx = 0.1\nkernel = \"gaussian\"\n", 16, "sph.kernel",
               "one of cubic-spline, wendland-c2");
}

TEST(SphCase, SmoothingRatioOutOfRange) {
  expect_error("[sph]\ndx = 0.1\nsmoothing_ratio = 3.0\n", 16, "sph.smoothing_ratio",
               "1 <= smoothing_ratio <= 2");
}

TEST(SphCase, StrengthFactorBelowOne) {
  expect_error("[sph]\ndx = 0.1\nstrength_factor = 0.8\n", 16, "sph.strength_factor",
               "1 <= strength_factor <= 100");
}

TEST(SphCase, WrongTypeInNestedTable) {
  expect_error("[sph]\ndx = 0.1\nartificial_viscosity = { alpha = \"high\" }\n", 16,
               "sph.artificial_viscosity.alpha", "wrong type: got a string (expected a number)");
}

TEST(SphCase, UnknownKeyInNestedTable) {
  expect_error("[sph]\ndx = 0.1\ngravity_loading = { dampng = 0.5 }\n", 16,
               "sph.gravity_loading.dampng", "did you mean 'damping'?");
}

TEST(SphCase, UnknownWall) {
  expect_error("[sph]\ndx = 0.1\nwalls = [\"left\", \"top\"]\n", 16, "sph.walls", "one of left, right");
}

TEST(SphCase, UnknownStressUpdate) {
  expect_error("[sph]\ndx = 0.1\nstress_update = \"implicit\"\n", 16, "sph.stress_update",
               "one of return-mapping, explicit");
}

TEST(SphCase, CflOutOfRange) {
  expect_error("[sph]\ndx = 0.1\ncfl = 0.9\n", 16, "sph.cfl", "0 < cfl <= 0.5");
}

// Periodic ends exclude walls on those ends; [] is the way to say "none".
TEST(SphCase, PeriodicSidesWithoutWalls) {
  expect_error("[sph]\ndx = 0.1\nperiodic = true\n", 16, "sph.periodic", "expected walls = [] with periodic = true");
  const auto study_case = read_case_text(std::string(valid_case) + "[sph]\ndx = 0.1\nwalls = []\nperiodic = true\n",
                                         "case.toml");
  EXPECT_TRUE(study_case.sph->walls.empty());
  EXPECT_TRUE(study_case.sph->periodic);
}
