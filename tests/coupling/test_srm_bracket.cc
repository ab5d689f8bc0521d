// Where the strength reduction starts (coupling/srm_run.h,
// with_starting_bracket): the case's srm.bracket, else around the LEM FOS
// of the same slope, else the declared default.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "core/dry.h"
#include "coupling/srm_run.h"
#include "lem/lem_analysis.h"
#include "../test_support.h"

using namespace slopelab;

namespace {

// Griffiths & Lane (1999) example 1 without the text `drop` matches.
core::Case griffiths_lane_1(const std::string& name, const std::regex& drop) {
  const std::string text =
      slopelab::testing::read_text(std::string(SLOPELAB_SOURCE_DIR) + "/benchmarks/verification/griffiths-lane-1/case.toml");
  const auto path = slopelab::testing::fresh_folder("srm_bracket_" + name) / "case.toml";
  std::ofstream(path) << std::regex_replace(text, drop, "");
  return core::read_case(path.string());
}

}  // namespace

TEST(StartingBracket, TheCasesBracketIsKept) {
  const core::Case study_case = griffiths_lane_1("given", std::regex("^$"));
  ASSERT_TRUE(study_case.srm->bracket_given);
  const core::Case started = coupling::with_starting_bracket(study_case, core::Dry{}).study_case;
  EXPECT_EQ(started.srm->bracket, (std::pair{1.0, 2.0}));
  EXPECT_EQ(started.srm->bracket_source, "srm.bracket");
}

TEST(StartingBracket, WithoutOneItIsAroundTheLemFactorOfSafety) {
  const core::Case study_case = griffiths_lane_1("lem", std::regex("bracket = [^\n]*\n"));
  ASSERT_FALSE(study_case.srm->bracket_given);
  // The independent LEM search of the same slope: Bishop 1.378 (Griffiths
  // & Lane quote Bishop & Morgenstern's charts, 1.380).
  const double bishop = lem::run_lem_analysis(study_case, core::Dry{}).critical.front().fos;
  EXPECT_NEAR(bishop, 1.38, 0.01);
  const core::Case started = coupling::with_starting_bracket(study_case, core::Dry{}).study_case;
  EXPECT_NEAR(started.srm->bracket.first, bishop / 1.2, 1e-12);
  EXPECT_NEAR(started.srm->bracket.second, bishop * 1.2, 1e-12);
  EXPECT_NE(started.srm->bracket_source.find("LEM bishop FOS 1.378"), std::string::npos)
      << started.srm->bracket_source;
}

TEST(StartingBracket, WithoutLemItIsTheDeclaredDefault) {
  const core::Case study_case =
      griffiths_lane_1("default", std::regex("bracket = [^\n]*\n|\\[lem\\][\\s\\S]*?\ngrid = [^\n]*\n"));
  ASSERT_FALSE(study_case.lem.has_value());
  const core::Case started = coupling::with_starting_bracket(study_case, core::Dry{}).study_case;
  EXPECT_EQ(started.srm->bracket, (std::pair{1.0, 2.0}));
  EXPECT_NE(started.srm->bracket_source.find("no [lem] table"), std::string::npos) << started.srm->bracket_source;
}
