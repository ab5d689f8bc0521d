#pragma once
// When a strength increment of the FE strength reduction is a collapse
// before it has used up srm.fem.max_iterations: the motion test of
// ElastoplasticSolver's solve_increment (fem/mechanics/elastoplastic_path.cc).
//
// Near the limit the out-of-balance force alone is a poor guide. Points
// switching between elastic and plastic (and between the return zones of
// Mohr–Coulomb) make it only piecewise smooth, and it hovers 10 to 100
// times above the tolerance both in increments that then converge and in
// increments that never do (measured on Griffiths & Lane 1999 example 1,
// docs/fem-srm.md). The motion of the iterates tells them apart. In a
// converging increment near the limit the body moves a lot, but its motion
// levels off: at F = 1.375 on that slope, max |u − u_committed| grew a
// hundredfold in seven iterations, then settled and the increment
// converged. In the failing increment after it the motion grew at every
// one of twenty iterations, from 2 mm to 7 m: each Newton correction
// carried the mass further instead of closing on an equilibrium, which is
// the collapse Griffiths & Lane (1999) read from the non-convergence.
#include <cstddef>

#include "fem/mechanics/elastoplastic_solver.h"

namespace slopelab::fem {

// Running away: after at least runaway_iterations iterations the relative
// residual is above runaway_residual_factor × tolerance, and the
// increment's motion (IncrementLog::displacement_history) grew by at least
// a factor runaway_growth at each of the last runaway_iterations
// iterations: 1.1⁸ ≈ 2.1 at least, with no sign of levelling off.
inline constexpr std::size_t runaway_iterations = 8;
inline constexpr double runaway_growth = 1.1;
inline constexpr double runaway_residual_factor = 10.0;

inline bool increment_running_away(const IncrementLog& log, double tolerance) {
  const auto& motion = log.displacement_history;
  if (log.relative_residual <= runaway_residual_factor * tolerance || motion.size() < runaway_iterations + 1)
    return false;
  for (std::size_t k = motion.size() - runaway_iterations; k < motion.size(); ++k)
    if (!(motion[k - 1] > 0.0) || motion[k] < runaway_growth * motion[k - 1]) return false;
  return true;
}

}  // namespace slopelab::fem
