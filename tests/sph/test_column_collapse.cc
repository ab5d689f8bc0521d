// Granular column collapse (the aluminium-bar experiment of Bui et al. 2008;
// Nguyen, Bui & Fukagawa 2015) at a CI resolution
// (dx = H0/10, 200 particles): the case file of
// benchmarks/verification/sph-column-collapse-a05 with a coarser dx, run
// through sph::run_runout. Checked against bounds that hold whatever the
// resolution: mass is conserved (the particle count), the deposit comes to
// rest, it is lower than the column and no steeper than the friction angle
// (a cohesionless deposit at rest cannot stand steeper than its angle of
// repose), the front has advanced, and the top at the wall stays within
// the column height. The runout against Lube et al. (2005) is printed and
// reported (docs/sph.md), not asserted: see the note there.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/case.h"
#include "sph/analyses/runout.h"

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST(ColumnCollapse, CoarseColumnSettlesWithinFrictionAngle) {
  std::string text = read_text(std::string(SLOPELAB_SOURCE_DIR) +
                               "/benchmarks/verification/sph-column-collapse-a05/case.toml");
  ASSERT_FALSE(text.empty());
  text.replace(text.find("dx = 0.005"), 10, "dx = 0.010");
  const auto study_case = slopelab::core::read_case_text(text, "collapse.toml");
  const auto result = slopelab::sph::run_runout(study_case, {});
  const double column_length = 0.2, column_height = 0.1, aspect = column_height / column_length;
  EXPECT_EQ(result.n_particles, 200u);
  EXPECT_TRUE(result.loading.at_rest);
  EXPECT_TRUE(result.at_rest);
  EXPECT_GT(result.runout_distance, 0.0);
  EXPECT_LE(result.final_height, column_height + 1e-9);
  EXPECT_GT(result.final_height, 0.3 * column_height);
  // Mean slope of the deposit from its top at the wall to the front.
  const double deposit_angle =
      std::atan2(result.final_height, result.final_toe) * 180.0 / M_PI;
  EXPECT_LT(deposit_angle, 19.8);
  const double lube = 1.2 * aspect * column_length;  // ΔL = 1.2 a L0, a < 1.8
  std::cout << "column collapse a = 0.5, dx = 0.01: runout " << result.runout_distance
            << " m (Lube et al. 2005: " << lube << " m), final height " << result.final_height
            << " m, deposit angle " << deposit_angle << " deg, " << result.steps << " steps\n";
}

namespace {

struct Deposit {
  double centre_x = 0.0, centre_y = 0.0;
};

Deposit collapse_deposit(const std::string& cfl, const std::string& stress_update) {
  std::string text = read_text(std::string(SLOPELAB_SOURCE_DIR) +
                               "/benchmarks/verification/sph-column-collapse-a1/case.toml");
  // At 5 mm (400 particles, twice the case's spacing), for a short test.
  text.replace(text.find("dx = 0.0025"), 11, "dx = 0.005");
  text.replace(text.find("cfl = 0.2"), 9, "cfl = " + cfl + "\nstress_update = \"" + stress_update + "\"");
  const auto result = slopelab::sph::run_runout(slopelab::core::read_case_text(text, "collapse.toml"), {});
  Deposit deposit;
  for (const auto& particle : result.final_particles) {
    deposit.centre_x += particle[2] / result.final_particles.size();
    deposit.centre_y += particle[3] / result.final_particles.size();
  }
  return deposit;
}

}  // namespace

// The return mapping's deposit does not depend on the step: the a = 1
// column (400 particles) at cfl 0.2 and 0.4 ends with the same centre of
// mass to 0.3 %, while the explicit update's centre of mass falls with the
// step (first order).
TEST(ColumnCollapse, ReturnMappingDepositDoesNotDependOnTheStep) {
  const Deposit small_step = collapse_deposit("0.2", "return-mapping");
  const Deposit large_step = collapse_deposit("0.4", "return-mapping");
  const Deposit explicit_small = collapse_deposit("0.2", "explicit");
  const Deposit explicit_large = collapse_deposit("0.4", "explicit");
  const double change = std::abs(large_step.centre_y / small_step.centre_y - 1.0);
  const double explicit_change = std::abs(explicit_large.centre_y / explicit_small.centre_y - 1.0);
  std::cout << "centre of mass height, cfl 0.2 -> 0.4: return mapping " << small_step.centre_y << " -> "
            << large_step.centre_y << ", explicit " << explicit_small.centre_y << " -> " << explicit_large.centre_y
            << "\n";
  EXPECT_LT(change, 3e-3);
  EXPECT_LT(std::abs(large_step.centre_x / small_step.centre_x - 1.0), 5e-3);
  EXPECT_LT(change, 0.5 * explicit_change);
}
