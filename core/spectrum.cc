#include "core/spectrum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slopelab::core {

std::complex<double> fourier_transform(const std::vector<double>& time, const std::vector<double>& values,
                                       double frequency) {
  if (time.size() != values.size()) throw std::invalid_argument("fourier_transform: sizes differ");
  const double omega = 2.0 * M_PI * frequency;
  std::complex<double> sum = 0.0;
  for (std::size_t k = 1; k < time.size(); ++k) {
    const double dt = time[k] - time[k - 1];
    sum += 0.5 * dt *
           (values[k - 1] * std::polar(1.0, -omega * time[k - 1]) + values[k] * std::polar(1.0, -omega * time[k]));
  }
  return sum;
}

double amplification(const std::vector<double>& time, const std::vector<double>& base_acceleration,
                     const std::vector<double>& relative_displacement, double frequency) {
  const double omega = 2.0 * M_PI * frequency;
  const std::complex<double> base = fourier_transform(time, base_acceleration, frequency);
  const std::complex<double> relative = fourier_transform(time, relative_displacement, frequency);
  const double base_magnitude = std::abs(base);
  if (!(base_magnitude > 0.0)) return 0.0;
  return std::abs(base - omega * omega * relative) / base_magnitude;
}

std::optional<double> first_resonance(const std::vector<double>& time, const std::vector<double>& base_acceleration,
                                      const std::vector<double>& relative_displacement, double lowest, double highest,
                                      int steps, double threshold) {
  if (!(highest > lowest) || steps < 2) return std::nullopt;
  const double step = (highest - lowest) / steps;
  std::vector<double> values(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k)
    values[static_cast<std::size_t>(k)] =
        amplification(time, base_acceleration, relative_displacement, lowest + k * step);
  for (int k = 1; k < steps; ++k) {
    const double here = values[static_cast<std::size_t>(k)];
    if (!(here > threshold)) continue;
    // A resonance, not a ripple of the finite record: the largest value
    // within ±10 % of its frequency (one step at least).
    const double frequency = lowest + k * step;
    const int window = std::max(1, static_cast<int>(std::lround(0.1 * frequency / step)));
    bool largest = true;
    for (int j = std::max(0, k - window); j <= std::min(steps, k + window) && largest; ++j)
      if (values[static_cast<std::size_t>(j)] > here) largest = false;
    if (!largest) continue;
    // Vertex of the parabola through it and its neighbours.
    const double before = values[static_cast<std::size_t>(k - 1)], after = values[static_cast<std::size_t>(k + 1)];
    const double curvature = before - 2.0 * here + after;
    const double shift = curvature < 0.0 ? 0.5 * (before - after) / curvature : 0.0;
    return frequency + shift * step;
  }
  return std::nullopt;
}

}  // namespace slopelab::core
