// [srm] and [footing] of the case file: defaults, values in SI, and one test
// per class of error (messages "FILE:LINE:COL: key.path: ...").
#include <gtest/gtest.h>

#include <regex>

#include "core/case.h"
#include "../case_error_support.h"

using slopelab::core::CaseError;
using slopelab::core::read_case_text;

namespace {

const char* base_case = R"(
[[materials]]
name = "clay"
unit_weight = 20.0
cohesion = 10.0
friction_angle = 20.0
youngs_modulus = 1.0e5
poisson_ratio = 0.3

[geometry]
surface = [[0.0, 10.0], [10.0, 10.0], [30.0, 20.0], [40.0, 20.0]]
base = 0.0
[[geometry.layers]]
material = "clay"
)";  // 14 lines: the first added line is line 15

void expect_error(const std::string& tables, int line, const std::string& key, const std::string& fragment) {
  const auto messages = slopelab::testing::case_errors(std::string(base_case) + tables);
  ASSERT_EQ(messages.size(), 1u) << (messages.empty() ? "accepted" : messages[0]);
  slopelab::testing::expect_case_message(messages[0], line, key, fragment);
}

}  // namespace

TEST(SrmCase, DefaultsAndValues) {
  const auto study_case = read_case_text(std::string(base_case) +
                                             "[srm]\nfos_tolerance = 0.02\n[srm.fem]\nmesh_size = 0.5\n"
                                             "model = \"drucker-prager\"\n",
                                         "case.toml");
  ASSERT_TRUE(study_case.srm);
  EXPECT_DOUBLE_EQ(study_case.srm->fos_tolerance, 0.02);
  EXPECT_DOUBLE_EQ(study_case.srm->bracket.first, 1.0);
  EXPECT_DOUBLE_EQ(study_case.srm->bracket.second, 2.0);
  EXPECT_EQ(study_case.srm->fem.degree, 2);
  EXPECT_EQ(study_case.srm->fem.model, "drucker-prager");
  EXPECT_DOUBLE_EQ(study_case.srm->fem.mesh_size, 0.5);
  EXPECT_EQ(study_case.srm->source_line, 15);
}

TEST(SrmCase, FootingValuesInSI) {
  const auto study_case = read_case_text(std::string(base_case) +
                                             "[footing]\nwidth = 2.0\nsettlement = 0.4\nsurcharge = 10.0\n"
                                             "interface = \"smooth\"\n",
                                         "case.toml");
  ASSERT_TRUE(study_case.footing);
  EXPECT_DOUBLE_EQ(study_case.footing->width, 2.0);
  EXPECT_DOUBLE_EQ(study_case.footing->surcharge, 10e3);
  EXPECT_FALSE(study_case.footing->rough);
  EXPECT_FALSE(study_case.footing->centre_x);
  EXPECT_EQ(study_case.footing->criterion, "peak-or-plateau");
}

TEST(SrmCase, BracketMustStartAbove0) {
  expect_error("[srm]\nbracket = [0.0, 2.0]\n", 16, "srm.bracket", "expected 0 < F_low < F_high");
}

TEST(SrmCase, BracketMustIncrease) {
  expect_error("[srm]\nbracket = [2.0, 1.0]\n", 16, "srm.bracket", "");
}

TEST(SrmCase, DegreeOutOfRange) {
  expect_error("[srm]\n[srm.fem]\ndegree = 4\n", 17, "srm.fem.degree", "3");
}

TEST(SrmCase, SerendipityNeedsQuadraticElements) {
  expect_error("[srm]\n[srm.fem]\ndegree = 3\nelement = \"serendipity\"\n", 18, "srm.fem.element", "degree = 2");
  expect_error("[footing]\nwidth = 2.0\nsettlement = 0.4\n[footing.fem]\nelement = \"8-node\"\n", 19,
               "footing.fem.element", "serendipity");
}

TEST(SrmCase, ElementIsRead) {
  const auto study_case =
      read_case_text(std::string(base_case) + "[footing]\nwidth = 2.0\nsettlement = 0.4\n[footing.fem]\n"
                                              "element = \"serendipity\"\nintegration = \"reduced\"\n",
                     "case.toml");
  ASSERT_TRUE(study_case.footing);
  EXPECT_EQ(study_case.footing->fem.element, "serendipity");
  EXPECT_EQ(study_case.footing->fem.integration, "reduced");
  const auto defaults = read_case_text(std::string(base_case) + "[srm]\n", "case.toml");
  EXPECT_EQ(defaults.srm->fem.element, "lagrange");
}

TEST(SrmCase, UnknownModel) {
  expect_error("[srm]\n[srm.fem]\nmodel = \"cam-clay\"\n", 17, "srm.fem.model", "mohr-coulomb");
}

TEST(SrmCase, UnknownParallelChoice) {
  expect_error("[srm]\n[srm.fem]\nparallel = \"mpi\"\n", 17, "srm.fem.parallel", "distributed");
}

TEST(SrmCase, UnknownIteration) {
  expect_error("[footing]\nwidth = 2.0\nsettlement = 0.4\n[footing.fem]\niteration = \"picard\"\n", 19,
               "footing.fem.iteration", "newton-then-elastic");
}

TEST(SrmCase, IterationIsRead) {
  const auto study_case = read_case_text(std::string(base_case) +
                                             "[srm]\n[srm.fem]\niteration = \"elastic-stiffness\"\n",
                                         "case.toml");
  ASSERT_TRUE(study_case.srm);
  EXPECT_EQ(study_case.srm->fem.iteration, "elastic-stiffness");
  EXPECT_EQ(read_case_text(base_case, "case.toml").srm, std::nullopt);
}

TEST(SrmCase, AdaptiveRefinementIsRead) {
  const auto study_case = read_case_text(std::string(base_case) +
                                             "[footing]\nwidth = 2.0\nsettlement = 0.4\n[footing.fem]\n"
                                             "adaptive_refinements = 3\nadaptive_fraction = 0.4\n",
                                         "case.toml");
  ASSERT_TRUE(study_case.footing);
  EXPECT_EQ(study_case.footing->fem.adaptive_refinements, 3);
  EXPECT_DOUBLE_EQ(study_case.footing->fem.adaptive_fraction, 0.4);
  const auto defaults = read_case_text(std::string(base_case) + "[srm]\n", "case.toml");
  EXPECT_EQ(defaults.srm->fem.adaptive_refinements, 0);
  EXPECT_DOUBLE_EQ(defaults.srm->fem.adaptive_fraction, 0.25);
}

TEST(SrmCase, AdaptiveFractionOutOfRange) {
  expect_error("[srm]\n[srm.fem]\nadaptive_fraction = 0.0\n", 17, "srm.fem.adaptive_fraction", "expected 0 < adaptive_fraction <= 1");
  expect_error("[srm]\n[srm.fem]\nadaptive_refinements = 7\n", 17, "srm.fem.adaptive_refinements", "expected 0 <= adaptive_refinements <= 6");
}

TEST(SrmCase, UnknownKeyInFem) {
  expect_error("[srm]\n[srm.fem]\nmesh_sise = 1.0\n", 17, "srm.fem.mesh_sise", "did you mean 'mesh_size'?");
}

TEST(SrmCase, FootingNeedsWidth) {
  expect_error("[footing]\nsettlement = 0.1\n", 15, "footing.width", "missing required key");
}

TEST(SrmCase, FootingSettlementMustReachTheCriterion) {
  expect_error("[footing]\nwidth = 2.0\nsettlement = 0.1\nsettlement_ratio = 0.1\n", 17, "footing.settlement",
               "expected settlement >= settlement_ratio * width");
}
