#pragma once
// What every analysis run of a command is told besides its case and water.
#include "core/non_finite_state.h"

namespace slopelab::coupling {

struct RunSettings {
  bool progress = false;    // progress lines on the terminal
  bool figure = true;       // draw the PNG figures (scripts/plot_*.py)
  bool checkpoint = false;  // write checkpoints into the result folder
  bool resume = false;      // continue from the checkpoint found there
  // Tests (--inject-nan): a NaN in the solver's state at this step.
  core::NanInjection nan_injection;
};

}  // namespace slopelab::coupling
