#pragma once
// What a case would need in memory, estimated from its input before any of
// it is allocated, against what the machine has: a case that cannot fit
// (an SPH spacing of 1 mm on a 1 km slope, an FE mesh of millions of
// cells) is refused as bad input (core::CaseError: the file, the line of
// the table, the key, the estimate and the limit; exit status 2) instead of
// being killed by the system half-way or swapping for hours.
#include <cstdint>
#include <string>
#include <vector>

#include "core/case.h"

namespace slopelab::core {

struct MemoryEstimate {
  std::string analysis;  // "SPH", "FE mechanics", "FE seepage"
  std::string key;       // the input that sets the size: "sph.dx"
  int line = 0;          // of the table holding `key`
  double count = 0.0;    // particles or degrees of freedom
  std::string counted;   // "particles", "degrees of freedom"
  double bytes = 0.0;
};

// The bytes per particle and per degree of freedom measured on this
// project's solvers (docs/performance.md; docs/reliability.md), with a
// margin, and the libraries' fixed share of every process.
inline constexpr double sph_bytes_per_particle = 1.5e3;
inline constexpr double fe_mechanics_bytes_per_dof = 12e3;  // sparse LU fill included
inline constexpr double fe_seepage_bytes_per_dof = 6e3;
inline constexpr double process_base_bytes = 200e6;

// SPH: soil particles ≈ section area / dx², boundary particles three rows
// along the base and the sides.
MemoryEstimate sph_memory_estimate(const Case& study_case);
// FE: cells ≈ area / mesh_size², nodes ≈ cells × degree², 2 DoFs per node
// (mechanics) or 1 (seepage).
MemoryEstimate fe_mechanics_memory_estimate(const Case& study_case, const FemSolverSettings& settings, int line,
                                            const std::string& table);
MemoryEstimate fe_seepage_memory_estimate(const Case& study_case);

// The estimates of the models `command` builds for `solver` ("fem", "sph"
// or ""): the SPH particles of runout and SPH srm / footing (and a study
// with a runout or SPH stability), the FE mesh of FE srm / footing, the
// seepage mesh of seepage, study and any run whose water comes from it.
std::vector<MemoryEstimate> memory_estimates(const Case& study_case, const std::string& command,
                                             const std::string& solver);

// The physical memory of this machine (bytes; /proc/meminfo MemTotal,
// else sysconf), the limit the estimates are held against.
double machine_memory_bytes();
// Throws CaseError for every estimate above `fraction` of `machine_bytes`.
void refuse_beyond_memory(const Case& study_case, const std::vector<MemoryEstimate>& estimates,
                          double machine_bytes = machine_memory_bytes(), double fraction = 0.9);

}  // namespace slopelab::core
