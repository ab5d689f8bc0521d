#pragma once
// A NaN or an infinity in a solver's state: not a result of the physics (a
// slope that fails, Newton that finds no equilibrium) but a fault, so it is
// never counted as a failed trial or the end of a curve. It ends the run
// with exit status 1; the message says where (the particle, the degree of
// freedom, the node) and when (time, step, load or strength factor).
#include <stdexcept>
#include <string>

namespace slopelab::core {

class NonFiniteState : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A deliberately broken state, for the tests that show a NaN is caught
// (`--inject-nan STEP`, a hidden option of the long commands): at step STEP
// of the solver's main loop — an SPH time step, an FE load or strength
// increment, a seepage time step — one value of its state becomes NaN.
// Negative: nothing is injected.
struct NanInjection {
  long at_step = -1;
  bool due(long step) const { return at_step >= 0 && step == at_step; }
};

}  // namespace slopelab::core
