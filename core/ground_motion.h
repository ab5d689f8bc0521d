#pragma once
// A ground motion ([earthquake]): the base acceleration of a slope as a
// time series, from a record or synthesised, with the table velocity and
// displacement that follow from it.
//
// The acceleration is linear between samples (a record is a sampled signal;
// a rectangular pulse is two samples at the same time, a jump). Velocity and
// displacement are the exact integrals of that piecewise-linear signal, so
// the table's motion is the one the record describes, with no integration
// error of its own; consumers (Newmark integration, moving SPH walls) use
// the same convention.
#include <string>
#include <vector>

#include "core/units.h"  // standard_gravity: records in g

namespace slopelab::core {


// How the table velocity and displacement are obtained (named in summaries).
inline constexpr const char* motion_integration_method =
    "exact integration of the acceleration taken linear between samples";

struct GroundMotion {
  std::vector<double> time;        // s, non-decreasing (equal times: a jump)
  std::vector<double> horizontal;  // m/s², of the base, towards +x of the case
  std::vector<double> vertical;    // m/s², upwards; empty when the motion has none
  std::string description;         // what it is, for summaries ("record …", "sine …")
  std::string baseline_correction = "none";

  std::size_t size() const { return time.size(); }
  bool has_vertical() const { return !vertical.empty(); }
  double duration() const { return time.empty() ? 0.0 : time.back() - time.front(); }
  // Largest |horizontal acceleration|, m/s².
  double peak_horizontal() const;
  // Linear between samples, 0 before the first and after the last one.
  double horizontal_at(double t) const;
};

// The motion of the shaking table (the base): acceleration, velocity and
// displacement at the motion's sample times, starting from rest at the
// first sample.
struct TableMotion {
  std::vector<double> time, acceleration, velocity, displacement;  // s, m/s², m/s, m
};
// Largest |value| (0 for none): peak acceleration, velocity, displacement.
double peak_magnitude(const std::vector<double>& values);

TableMotion integrate_table_motion(const std::vector<double>& time, const std::vector<double>& acceleration);

// The table at time t (s, on the motion's clock), exactly as integrated:
// the acceleration linear between samples, so the velocity quadratic and
// the displacement cubic; at rest where it started before the first sample;
// after the last one moving on with its final velocity (zero after a
// baseline correction). At a jump (two samples at one time) the state just
// after it.
struct TableState {
  double acceleration = 0.0, velocity = 0.0, displacement = 0.0;  // m/s², m/s, m
};
TableState table_state_at(const TableMotion& motion, double t);

// Multiplies both components by `factor`.
void scale_motion(GroundMotion& motion, double factor);

// Baseline correction: subtracts c0 + c1 t (t from the first sample) from the
// horizontal acceleration, with c0 and c1 chosen so that the table's velocity
// and displacement at the end of the motion are zero: the table comes back
// to rest where it started (no drift). The vertical component gets its own
// c0, c1. (A least-squares polynomial fitted to the displacement only
// reduces the drift; a shaking table has to end where it started.)
void correct_baseline_linear(GroundMotion& motion);

// a(t) = amplitude · sin(2π f t) · envelope(t) over `cycles` periods, the
// envelope rising linearly from 0 to 1 over the first `ramp_cycles` and
// falling back to 0 over the last ones; sampled every `time_step`, plus a
// sample at the end. Amplitude in m/s².
GroundMotion sine_motion(double amplitude, double frequency, double cycles, double ramp_cycles,
                         double time_step);

// a(t) = amplitude for 0 <= t < duration, 0 afterwards (the rectangular pulse
// of Newmark 1965), ending `quiet` seconds after the pulse.
GroundMotion rectangular_pulse(double amplitude, double duration, double quiet);

}  // namespace slopelab::core
