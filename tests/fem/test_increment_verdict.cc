// The running-away test of strength increments (fem/mechanics/increment_verdict.h)
// on the measured iterations of Griffiths & Lane (1999) example 1 at its
// verification mesh (1.5 m, 15 258 DOFs), whose outcome is known from
// letting Newton run to max_iterations: the increment to F = 1.375 converged
// after its motion had grown a hundredfold; the smallest increment to
// F = 1.38125 never converged in 30 iterations, its motion growing to 7 m.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fem/mechanics/increment_verdict.h"

using namespace slopelab;

namespace {

constexpr double tolerance = 1e-3;  // srm.fem.newton_tolerance of the case

// The iterations of an increment up to (and including) `count`.
fem::IncrementLog prefix(const std::vector<double>& residuals, const std::vector<double>& motion, std::size_t count) {
  fem::IncrementLog log;
  log.residual_history.assign(residuals.begin(), residuals.begin() + static_cast<std::ptrdiff_t>(count));
  log.displacement_history.assign(motion.begin(), motion.begin() + static_cast<std::ptrdiff_t>(count));
  log.relative_residual = log.residual_history.back();
  log.iterations = static_cast<int>(count) - 1;
  return log;
}

// The first iteration at which the test stops the increment (−1: never).
int first_runaway(const std::vector<double>& residuals, const std::vector<double>& motion) {
  for (std::size_t count = 1; count <= residuals.size(); ++count)
    if (fem::increment_running_away(prefix(residuals, motion, count), tolerance)) return static_cast<int>(count) - 1;
  return -1;
}

}  // namespace

TEST(IncrementVerdict, AConvergingIncrementWhoseMotionLevelsOffIsNotStopped) {
  // F 1.35 → 1.375: converged at iteration 18 (relative residual 1.3e-4).
  const std::vector<double> residuals{0.00513, 0.0475, 0.0316, 0.063,  0.111,  0.062,  0.0525,
                                      0.0613,  0.0342, 0.0262, 0.0177, 0.0132, 0.0177, 0.0157,
                                      0.00912, 0.00828, 0.00411, 0.0019, 0.000128};
  const std::vector<double> motion{0,     0.00347, 0.0119, 0.0461, 0.0867, 0.168, 0.246, 0.306, 0.316, 0.31,
                                   0.321, 0.323,   0.326,  0.324,  0.327,  0.334, 0.334, 0.335, 0.336};
  EXPECT_EQ(first_runaway(residuals, motion), -1);
}

TEST(IncrementVerdict, AnIncrementWhoseMotionKeepsGrowingIsStoppedEarly) {
  // F 1.378125 → 1.38125 (the smallest increment): 30 iterations without
  // convergence, the motion growing from 0.8 mm to 7.2 m.
  const std::vector<double> residuals{0.00135, 0.0195, 0.0416, 0.00599, 0.00273, 0.00334, 0.0135, 0.0104,
                                      0.012,   0.0251, 0.0303, 0.0378,  0.0525,  0.083,   0.0666, 0.068,
                                      0.0575,  0.0567, 0.0482, 0.0489,  0.0444,  0.0427,  0.0416, 0.0401,
                                      0.0387,  0.0377, 0.0529, 0.0571,  0.0587,  0.0707,  0.16};
  const std::vector<double> motion{0,      0.000461, 0.000133, 7.8e-05, 0.000194, 0.00025, 0.0008, 0.00232,
                                   0.00425, 0.00905, 0.0173,   0.0321,  0.0633,   0.116,   0.206,  0.236,
                                   0.313,  0.404,    0.521,    0.576,   0.78,     0.867,   0.975,  1.11,
                                   1.26,   1.51,     1.85,     2.32,    3.05,     4.43,    7.16};
  // Eight growing iterations after the fourth: stopped at the eleventh
  // instead of the thirtieth.
  EXPECT_EQ(first_runaway(residuals, motion), 11);
}

TEST(IncrementVerdict, GrowthWithTheResidualNearTheToleranceIsNotARunaway) {
  // The motion of a slowly converging increment may creep up while the
  // residual is within 10 x tolerance: that is convergence, not collapse.
  std::vector<double> residuals, motion;
  for (int k = 0; k <= 20; ++k) {
    residuals.push_back(5e-3);
    motion.push_back(k == 0 ? 0.0 : 1e-4 * std::pow(1.2, k));
  }
  EXPECT_EQ(first_runaway(residuals, motion), -1);
  for (double& residual : residuals) residual = 2e-2;
  EXPECT_EQ(first_runaway(residuals, motion), 9);
}
