#include "core/ground_motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slopelab::core {

double peak_magnitude(const std::vector<double>& values) {
  double peak = 0.0;
  for (double value : values) peak = std::max(peak, std::abs(value));
  return peak;
}

double GroundMotion::peak_horizontal() const { return peak_magnitude(horizontal); }

double GroundMotion::horizontal_at(double t) const {
  if (time.empty() || t < time.front() || t > time.back()) return 0.0;
  // The first sample after t; at a jump (two equal times) the later value.
  const auto after = std::upper_bound(time.begin(), time.end(), t);
  if (after == time.end()) return horizontal.back();
  const std::size_t i = static_cast<std::size_t>(after - time.begin());
  const double t0 = time[i - 1], t1 = time[i];
  const double weight = (t - t0) / (t1 - t0);
  return horizontal[i - 1] + weight * (horizontal[i] - horizontal[i - 1]);
}

TableMotion integrate_table_motion(const std::vector<double>& time, const std::vector<double>& acceleration) {
  if (time.size() != acceleration.size()) throw std::invalid_argument("integrate_table_motion: sizes differ");
  TableMotion motion;
  motion.time = time;
  motion.acceleration = acceleration;
  motion.velocity.assign(time.size(), 0.0);
  motion.displacement.assign(time.size(), 0.0);
  for (std::size_t i = 1; i < time.size(); ++i) {
    // Exact for a(t) linear over the step: v' = a, d' = v.
    const double h = time[i] - time[i - 1];
    const double a0 = acceleration[i - 1], a1 = acceleration[i];
    motion.velocity[i] = motion.velocity[i - 1] + 0.5 * h * (a0 + a1);
    motion.displacement[i] = motion.displacement[i - 1] + motion.velocity[i - 1] * h + h * h * (2.0 * a0 + a1) / 6.0;
  }
  return motion;
}

TableState table_state_at(const TableMotion& motion, double t) {
  const std::vector<double>& time = motion.time;
  if (time.empty() || t < time.front()) return {};
  if (t >= time.back()) {
    const double since_end = t - time.back();
    return {0.0, motion.velocity.back(), motion.displacement.back() + motion.velocity.back() * since_end};
  }
  // The interval [t_k, t_{k+1}) holding t (after a jump: the later sample).
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin()) - 1;
  const double tau = t - time[k], h = time[k + 1] - time[k];
  const double a0 = motion.acceleration[k], slope = (motion.acceleration[k + 1] - a0) / h;
  return {a0 + slope * tau, motion.velocity[k] + a0 * tau + 0.5 * slope * tau * tau,
          motion.displacement[k] + motion.velocity[k] * tau + 0.5 * a0 * tau * tau + slope * tau * tau * tau / 6.0};
}

void scale_motion(GroundMotion& motion, double factor) {
  for (double& a : motion.horizontal) a *= factor;
  for (double& a : motion.vertical) a *= factor;
}

namespace {

// Subtracts c0 + c1 τ (τ = t − t_first) so that the end velocity and
// displacement of the table vanish: with V, D those of the uncorrected
// series over T, c0 T + c1 T²/2 = V and c0 T²/2 + c1 T³/6 = D. A linear
// correction is integrated exactly, so the corrected series ends at rest.
void remove_linear_baseline(const std::vector<double>& time, std::vector<double>& acceleration) {
  if (time.size() < 2) return;
  const double duration = time.back() - time.front();
  if (duration <= 0.0) return;
  const TableMotion table = integrate_table_motion(time, acceleration);
  const double end_velocity = table.velocity.back(), end_displacement = table.displacement.back();
  const double c1 = (6.0 * end_velocity * duration - 12.0 * end_displacement) / (duration * duration * duration);
  const double c0 = end_velocity / duration - 0.5 * c1 * duration;
  for (std::size_t i = 0; i < time.size(); ++i) acceleration[i] -= c0 + c1 * (time[i] - time.front());
}

}  // namespace

void correct_baseline_linear(GroundMotion& motion) {
  remove_linear_baseline(motion.time, motion.horizontal);
  if (motion.has_vertical()) remove_linear_baseline(motion.time, motion.vertical);
  motion.baseline_correction = "linear";
}

GroundMotion sine_motion(double amplitude, double frequency, double cycles, double ramp_cycles, double time_step) {
  if (!(frequency > 0.0) || !(cycles > 0.0) || !(time_step > 0.0) || ramp_cycles < 0.0 || 2.0 * ramp_cycles > cycles)
    throw std::invalid_argument("sine_motion: invalid parameters");
  GroundMotion motion;
  const double end = cycles / frequency, ramp = ramp_cycles / frequency;
  const double omega = 2.0 * M_PI * frequency;
  const auto steps = static_cast<std::size_t>(std::ceil(end / time_step - 1e-9));
  for (std::size_t i = 0; i <= steps; ++i) {
    const double t = std::min(end, static_cast<double>(i) * time_step);
    double envelope = 1.0;
    if (ramp > 0.0) envelope = std::clamp(std::min(t, end - t) / ramp, 0.0, 1.0);
    motion.time.push_back(t);
    motion.horizontal.push_back(amplitude * envelope * std::sin(omega * t));
  }
  return motion;
}

GroundMotion rectangular_pulse(double amplitude, double duration, double quiet) {
  if (!(duration > 0.0) || quiet < 0.0) throw std::invalid_argument("rectangular_pulse: invalid parameters");
  GroundMotion motion;
  motion.time = {0.0, duration, duration};
  motion.horizontal = {amplitude, amplitude, 0.0};
  if (quiet > 0.0) {
    motion.time.push_back(duration + quiet);
    motion.horizontal.push_back(0.0);
  }
  return motion;
}

}  // namespace slopelab::core
