#pragma once
// Fourier transforms of sampled signals at chosen frequencies, and the
// amplification function of a site-response record (the first natural
// frequency of a soil layer from the motion of its surface relative to its
// base, as a shaking-table or site-response analysis reads it).
#include <complex>
#include <optional>
#include <vector>

namespace slopelab::core {

// X(f) = ∫ x(t) e^{−2πi f t} dt over the samples (t_k, x_k), x linear
// between samples (trapezoidal rule; times increasing).
std::complex<double> fourier_transform(const std::vector<double>& time, const std::vector<double>& values,
                                       double frequency);

// The amplification of the absolute surface motion over the base motion,
// |A_base(f) − (2πf)² U_rel(f)| / |A_base(f)|, from the base acceleration
// a_base(t) and the surface displacement relative to the base u_rel(t)
// (a_surface = a_base + ü_rel, so Â_surface = Â_base − ω² Û_rel): the
// transfer function of the surface's acceleration, 1 / cos(ωH/V_s) for an
// undamped uniform layer (Kramer 1996, §7.2), whose first peak is at
// V_s / (4H).
double amplification(const std::vector<double>& time, const std::vector<double>& base_acceleration,
                     const std::vector<double>& relative_displacement, double frequency);

// The first resonance: scanning f upwards from `lowest` to `highest` in
// `steps` equal steps, the first frequency whose amplification exceeds
// `threshold` and is the largest within ±10 % of it (so that the ripple a
// finite record puts on the rising flank is not taken for a peak), refined
// by a parabola through it and its neighbours. None when there is none.
std::optional<double> first_resonance(const std::vector<double>& time, const std::vector<double>& base_acceleration,
                                      const std::vector<double>& relative_displacement, double lowest, double highest,
                                      int steps, double threshold = 2.0);

}  // namespace slopelab::core
