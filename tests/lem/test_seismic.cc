// Newmark's sliding block against closed forms (rectangular pulse, sine
// pulse), Jibson's (2007) regression by hand, and the yield acceleration of
// a planar wedge against the rigid-block equilibrium.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/case.h"
#include "core/dry.h"
#include "core/ground_motion.h"
#include "core/ground_motion_record.h"
#include "lem/newmark.h"
#include "lem/yield_acceleration.h"

namespace slopelab::lem {
namespace {

constexpr double g = core::standard_gravity;

// Newmark (1965): a pulse of A g for t0 against a yield acceleration N g
// leaves u = V²/(2 g N) (1 − N/A), V = A g t0.
TEST(Newmark, RectangularPulseMatchesTheClosedForm) {
  for (const auto& [amplitude, duration, yield] :
       {std::tuple{0.5, 0.2, 0.1}, std::tuple{0.3, 0.5, 0.25}, std::tuple{1.2, 0.05, 0.6}}) {
    const core::GroundMotion pulse = core::rectangular_pulse(amplitude * g, duration, 1.0);
    const NewmarkResult block = newmark_sliding_block(pulse.time, pulse.horizontal, yield * g);
    const double velocity = amplitude * g * duration;
    const double expected = velocity * velocity / (2.0 * g * yield) * (1.0 - yield / amplitude);
    EXPECT_NEAR(block.permanent_displacement, expected, 1e-12 * expected) << amplitude << " " << yield;
    ASSERT_EQ(block.episodes.size(), 1u);
    // It stops when (A − N) g t0 − N g (t − t0) = 0.
    EXPECT_NEAR(block.episodes[0].end, duration * amplitude / yield, 1e-12);
    EXPECT_NEAR(block.episodes[0].start, 0.0, 1e-15);
  }
}

TEST(Newmark, BlockStillSlidingAtTheEndDeceleratesToRest) {
  const core::GroundMotion pulse = core::rectangular_pulse(0.5 * g, 0.2, 0.0);
  const NewmarkResult block = newmark_sliding_block(pulse.time, pulse.horizontal, 0.1 * g);
  const double velocity = 0.5 * g * 0.2;
  EXPECT_NEAR(block.permanent_displacement, velocity * velocity / (2.0 * g * 0.1) * 0.8, 1e-12);
  EXPECT_NEAR(block.time.back(), 1.0, 1e-12);
  EXPECT_EQ(block.relative_velocity.back(), 0.0);
}

TEST(Newmark, NoSlidingBelowTheYieldAcceleration) {
  const core::GroundMotion sine = core::sine_motion(0.099 * g, 2.0, 10.0, 0.0, 1e-3);
  const NewmarkResult block = newmark_sliding_block(sine.time, sine.horizontal, 0.1 * g);
  EXPECT_EQ(block.permanent_displacement, 0.0);
  EXPECT_TRUE(block.episodes.empty());
  EXPECT_THROW(newmark_sliding_block(sine.time, sine.horizontal, 0.0), std::invalid_argument);
}

// One cycle of a = A g sin ωt, then nothing. The block starts when
// A sin ωt1 = N and, while sliding, v(t) = g[(A/ω)(cos ωt1 − cos ωt) − N (t − t1)],
// u(t) = g[(A/ω) cos ωt1 (t − t1) − (A/ω²)(sin ωt − sin ωt1) − N (t − t1)²/2];
// it stops at the first root t2 > t1 of v (found by bisection here), within
// the cycle for these amplitudes (the negative half-cycle decelerates it).
double sine_cycle_displacement(double amplitude, double yield, double omega) {
  const double t1 = std::asin(yield / amplitude) / omega;
  const double period = 2.0 * M_PI / omega;
  auto velocity = [&](double t) {
    return g * (amplitude / omega * (std::cos(omega * t1) - std::cos(omega * t)) - yield * (t - t1));
  };
  // v > 0 just after t1 until its root; past the peak of a (t = period/4).
  double low = 0.25 * period, high = period;
  EXPECT_GT(velocity(low), 0.0);
  EXPECT_LT(velocity(high), 0.0);
  for (int i = 0; i < 200; ++i) {
    const double middle = 0.5 * (low + high);
    (velocity(middle) > 0.0 ? low : high) = middle;
  }
  const double t2 = 0.5 * (low + high);
  return g * (amplitude / omega * std::cos(omega * t1) * (t2 - t1) -
              amplitude / (omega * omega) * (std::sin(omega * t2) - std::sin(omega * t1)) -
              0.5 * yield * (t2 - t1) * (t2 - t1));
}

TEST(Newmark, SineCycleMatchesTheExactSolution) {
  const double frequency = 1.5, omega = 2.0 * M_PI * frequency;
  for (const auto& [amplitude, yield] : {std::pair{0.5, 0.1}, std::pair{0.3, 0.2}, std::pair{0.8, 0.05}}) {
    const core::GroundMotion sine = core::sine_motion(amplitude * g, frequency, 1.0, 0.0, 1e-4);
    const NewmarkResult block = newmark_sliding_block(sine.time, sine.horizontal, yield * g);
    const double expected = sine_cycle_displacement(amplitude, yield, omega);
    EXPECT_NEAR(block.permanent_displacement, expected, 1e-5 * expected) << amplitude << " " << yield;
    ASSERT_EQ(block.episodes.size(), 1u);
    EXPECT_NEAR(block.episodes[0].start, std::asin(yield / amplitude) / omega, 1e-6);
  }
}

// Repeated cycles slide once per cycle, each the same (the block starts
// each cycle from rest): n cycles give n times one.
TEST(Newmark, EveryCycleAddsTheSameDisplacement) {
  const double frequency = 2.0, omega = 2.0 * M_PI * frequency;
  const core::GroundMotion sine = core::sine_motion(0.4 * g, frequency, 6.0, 0.0, 1e-4);
  const NewmarkResult block = newmark_sliding_block(sine.time, sine.horizontal, 0.15 * g);
  ASSERT_EQ(block.episodes.size(), 6u);
  EXPECT_NEAR(block.permanent_displacement, 6.0 * sine_cycle_displacement(0.4, 0.15, omega), 1e-4 * block.permanent_displacement);
  for (std::size_t i = 1; i < block.time.size(); ++i) {
    EXPECT_GE(block.displacement[i], block.displacement[i - 1]);
    EXPECT_GE(block.relative_velocity[i], 0.0);
  }
  // A long record sampled coarsely (100 samples per period, 10^5 samples).
  const core::GroundMotion long_sine = core::sine_motion(0.4 * g, frequency, 1000.0, 0.0, 0.005);
  const NewmarkResult long_block = newmark_sliding_block(long_sine.time, long_sine.horizontal, 0.15 * g);
  EXPECT_EQ(long_block.episodes.size(), 1000u);
  EXPECT_NEAR(long_block.permanent_displacement, 1000.0 * sine_cycle_displacement(0.4, 0.15, omega),
              1e-3 * long_block.permanent_displacement);
}

// A real record: Mammoth Lakes 1980 CVK-090 from the record library of
// USGS SLAMMER, scaled as SLAMMER scales it to 0.4 g (by 0.4 / 0.416), k_y =
// 0.1. SLAMMER 1.1 (trapezoidal steps, the block stopped at the end of a
// step): 9.24595 cm normal, 9.89190 cm inverse; pySLAMMER's acceptance rule
// against it is 2 %. An independent exact piecewise-linear integration
// (written apart from this code, in Python, with g = 9.80665 m/s²) gives
// 9.16892 and 9.85798 cm; D scales with g, so here × 9.81 / 9.80665.
TEST(Newmark, SlammerRecordAgainstSlammerAndAnExactIntegration) {
  const core::MotionRecordReading reading =
      core::read_motion_record(std::string(SLOPELAB_SOURCE_DIR) + "/benchmarks/records/mammoth_lakes1_1980_cvk090.csv");
  ASSERT_TRUE(reading.errors.empty()) << reading.errors.front();
  ASSERT_EQ(reading.record.time.size(), 5861u);
  std::vector<double> normal, inverse;
  for (double a : reading.record.horizontal) {
    normal.push_back(a * (0.4 / 0.416) * g);
    inverse.push_back(-normal.back());
  }
  const double g_ratio = g / 9.80665;
  const double normal_cm = 100.0 * newmark_sliding_block(reading.record.time, normal, 0.1 * g).permanent_displacement;
  const double inverse_cm = 100.0 * newmark_sliding_block(reading.record.time, inverse, 0.1 * g).permanent_displacement;
  EXPECT_NEAR(normal_cm, 9.16892 * g_ratio, 2e-5 * normal_cm);
  EXPECT_NEAR(inverse_cm, 9.85798 * g_ratio, 2e-5 * inverse_cm);
  EXPECT_NEAR(normal_cm, 9.24595, 0.02 * 9.24595);
  EXPECT_NEAR(inverse_cm, 9.89190, 0.02 * 9.89190);
}

// By hand: r = 0.5 gives log10 D = 0.215 + (2.341 − 1.438) log10 0.5 = −0.05683, D = 0.8774 cm.
TEST(Jibson2007, RegressionByHand) {
  const JibsonEstimate half = jibson_2007_displacement(0.5);
  ASSERT_TRUE(half.applicable);
  EXPECT_NEAR(half.displacement, 0.008774, 2e-6);
  EXPECT_NEAR(half.upper / half.displacement, std::pow(10.0, 0.510), 1e-9);
  EXPECT_NEAR(half.displacement / half.lower, std::pow(10.0, 0.510), 1e-9);
  // r = 0.1: 0.215 + 2.341 log10 0.9 + 1.438 = 1.54588, D = 35.15 cm.
  EXPECT_NEAR(jibson_2007_displacement(0.1).displacement, 0.3515, 2e-4);
  EXPECT_FALSE(jibson_2007_displacement(1.0).applicable);
  EXPECT_FALSE(jibson_2007_displacement(0.0).applicable);
}

// A Culmann wedge (H = 10 m, 60° face, the plane through the toe at 40°,
// c' = 10 kPa, φ' = 30°, γ = 20 kN/m³): force equilibrium of the rigid
// wedge of weight W and base L under k W gives
//   F(k) = [c L + W (cos θ − k sin θ) tan φ] / [W (sin θ + k cos θ)],
//   k_y = [c L + W (tan φ cos θ − sin θ)] / [W (cos θ + tan φ sin θ)].
// A method that satisfies force equilibrium of the whole mass on a plane
// (Janbu's) reproduces it whatever its interslice forces. (Spencer's finds a
// negative normal force on the thin slices at the crest once k > 0 and
// rejects the surface.)
TEST(YieldAcceleration, PlanarWedgeMatchesRigidBlockEquilibrium) {
  const double height = 10.0, face = 60.0 * M_PI / 180.0, plane = 40.0 * M_PI / 180.0;
  const double face_top_x = 20.0 + height / std::tan(face), plane_top_x = 20.0 + height / std::tan(plane);
  const double weight = 20e3 * 0.5 * (plane_top_x - face_top_x) * height;  // N/m
  const double length = height / std::sin(plane);
  const double cohesion = 10e3, tan_phi = std::tan(30.0 * M_PI / 180.0);
  const double expected = (cohesion * length + weight * (tan_phi * std::cos(plane) - std::sin(plane))) /
                          (weight * (std::cos(plane) + tan_phi * std::sin(plane)));
  const std::string text = R"([[materials]]
name = "soil"
unit_weight = 20.0
cohesion = 10.0
friction_angle = 30.0
[geometry]
surface = [[0.0, 0.0], [20.0, 0.0], [)" + std::to_string(face_top_x) + R"(, 10.0], [60.0, 10.0]]
base = -10.0
[[geometry.layers]]
material = "soil"
[lem]
methods = ["janbu"]
slices = 50
[lem.search]
surface = [[20.0, 0.0], [)" + std::to_string(plane_top_x) + ", 10.0]]\n";
  const core::Case wedge = core::read_case_text(text, "wedge.toml");
  const core::Dry dry;
  const auto results = find_yield_accelerations(wedge, dry, 1e-5, 1.0);
  ASSERT_EQ(results.size(), 1u);
  for (const YieldAcceleration& result : results) {
    EXPECT_EQ(result.status, YieldAcceleration::Status::found) << result.method;
    EXPECT_NEAR(result.coefficient, expected, 2e-4) << result.method;
    EXPECT_NEAR(result.surface.fos, 1.0, 1e-3) << result.method;
    EXPECT_GT(result.static_fos, 1.0);
    EXPECT_GT(result.trials.size(), 10u);
    EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
  }
}

TEST(YieldAcceleration, StaticallyFailingAndVeryStableSlopes) {
  auto slope = [](double cohesion) {
    return R"([[materials]]
name = "soil"
unit_weight = 20.0
cohesion = )" + std::to_string(cohesion) + R"(
friction_angle = 10.0
[geometry]
surface = [[0.0, 0.0], [20.0, 0.0], [30.0, 10.0], [60.0, 10.0]]
base = -10.0
[[geometry.layers]]
material = "soil"
[lem]
methods = ["bishop"]
[lem.search]
grid = { x = [20, 35], y = [12, 30], nx = 5, ny = 5, radii = 5 }
)";
  };
  const core::Dry dry;
  const auto weak = find_yield_accelerations(core::read_case_text(slope(1.0), "weak.toml"), dry, 1e-3, 1.0);
  EXPECT_EQ(weak.at(0).status, YieldAcceleration::Status::fails_statically);
  EXPECT_LT(weak[0].static_fos, 1.0);
  EXPECT_EQ(weak[0].coefficient, 0.0);
  const auto strong = find_yield_accelerations(core::read_case_text(slope(500.0), "strong.toml"), dry, 1e-3, 0.3);
  EXPECT_EQ(strong.at(0).status, YieldAcceleration::Status::above_maximum);
  EXPECT_EQ(strong[0].coefficient, 0.3);
}

// A section too short behind the crest for the deep surfaces of a large k:
// the critical circle of k = 0.8 and more would leave through the section's
// end, so the searched minimum rises with k and the bracketing would report
// k_y > 1 (the FOS at k = 1 is well above 1). The rise is reported.
TEST(YieldAcceleration, AnFosThatRisesWithKIsReported) {
  const std::string text = R"([[materials]]
name = "soil"
unit_weight = 16.48
cohesion = 1.5
friction_angle = 22.56
[geometry]
surface = [[0.0, 0.5], [0.4, 0.5], [0.9, 0.0005], [1.0, 0.0005]]
base = 0.0
[[geometry.layers]]
material = "soil"
[lem]
methods = ["spencer"]
[lem.search]
grid = { x = [0.3, 1.3], y = [0.55, 1.6], nx = 10, ny = 10, radii = 10 }
)";
  const core::Dry dry;
  const auto results = find_yield_accelerations(core::read_case_text(text, "short.toml"), dry, 1e-3, 1.0);
  ASSERT_EQ(results.size(), 1u);
  ASSERT_FALSE(results[0].warnings.empty());
  EXPECT_NE(results[0].warnings[0].find("spencer: the FOS rises with k"), std::string::npos) << results[0].warnings[0];
  EXPECT_NE(results[0].warnings[0].find("k_y is not reliable"), std::string::npos) << results[0].warnings[0];
}

}  // namespace
}  // namespace slopelab::lem
