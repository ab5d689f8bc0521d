// Fourier transforms at chosen frequencies against closed forms, and the
// first resonance of a damped single-degree-of-freedom oscillator on a
// shaken base found where its natural frequency is.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/spectrum.h"

namespace slopelab::core {
namespace {

// A rectangular pulse of height 1 over [0, τ): |X(f)| = |sin(π f τ) / (π f)|.
TEST(Spectrum, FourierTransformOfARectangularPulse) {
  std::vector<double> time, values;
  const double tau = 0.1, dt = 1e-5;
  for (int k = 0; k <= 50000; ++k) {
    time.push_back(k * dt);
    values.push_back(k * dt < tau - 0.5 * dt ? 1.0 : 0.0);
  }
  for (const double f : {1.0, 3.3, 7.0}) {
    const double expected = std::abs(std::sin(M_PI * f * tau) / (M_PI * f));
    EXPECT_NEAR(std::abs(fourier_transform(time, values, f)), expected, 1e-4) << f << " Hz";
  }
  // A cosine over whole periods: half its length at its own frequency.
  std::vector<double> cosine;
  for (double t : time) cosine.push_back(std::cos(2.0 * M_PI * 10.0 * t));
  EXPECT_NEAR(std::abs(fourier_transform(time, cosine, 10.0)), 0.25, 1e-6);
}

// ü + 2ζω_n u̇ + ω_n² u = −a_base(t) (u relative to the base), a short
// base pulse, integrated with RK4 at a small step: the amplification's
// first peak is at ω_n √(1 − …) ≈ ω_n for ζ = 0.02 (to 0.1 %).
TEST(Spectrum, FirstResonanceOfADampedOscillatorIsItsNaturalFrequency) {
  const double natural = 7.3, omega_n = 2.0 * M_PI * natural, zeta = 0.02, dt = 1e-4;
  auto base = [](double t) { return t < 0.01 ? 1.0 : 0.0; };
  std::vector<double> time, acceleration, relative;
  double u = 0.0, v = 0.0;
  for (int k = 0; k <= 60000; ++k) {
    const double t = k * dt;
    time.push_back(t);
    acceleration.push_back(base(t));
    relative.push_back(u);
    auto rate = [&](double tt, double uu, double vv) {
      return std::pair<double, double>{vv, -base(tt) - 2.0 * zeta * omega_n * vv - omega_n * omega_n * uu};
    };
    const auto k1 = rate(t, u, v);
    const auto k2 = rate(t + 0.5 * dt, u + 0.5 * dt * k1.first, v + 0.5 * dt * k1.second);
    const auto k3 = rate(t + 0.5 * dt, u + 0.5 * dt * k2.first, v + 0.5 * dt * k2.second);
    const auto k4 = rate(t + dt, u + dt * k3.first, v + dt * k3.second);
    u += dt / 6.0 * (k1.first + 2.0 * k2.first + 2.0 * k3.first + k4.first);
    v += dt / 6.0 * (k1.second + 2.0 * k2.second + 2.0 * k3.second + k4.second);
  }
  const auto peak = first_resonance(time, acceleration, relative, 1.0, 30.0, 300);
  ASSERT_TRUE(peak.has_value());
  EXPECT_NEAR(*peak, natural, 1e-3 * natural);
  // The peak's height is about 1 / (2ζ) = 25.
  EXPECT_NEAR(amplification(time, acceleration, relative, natural), 1.0 / (2.0 * zeta), 2.0);
  // Nothing rises above 2 below 5 Hz.
  EXPECT_FALSE(first_resonance(time, acceleration, relative, 0.5, 5.0, 100).has_value());
}

}  // namespace
}  // namespace slopelab::core
