// Fuzzing harness: the rainfall of a seepage case. The bytes are the body
// of the [rainfall] table (hyetograph, interpolation, anything else) of an
// otherwise valid transient seepage case with a rainfall boundary. The
// reader must accept it or throw core::CaseError; an accepted hyetograph
// must hold what docs/case-file.md promises: times strictly increasing,
// intensities finite and >= 0, and so every intensity the solver asks for
// finite and >= 0.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/case.h"

namespace {

const char* base_case = R"(title = "fuzzed rainfall"
[[materials]]
name = "silty residual soil"
unit_weight = 21.0
cohesion = 20.6
friction_angle = 20.0
hydraulic_conductivity = 3.0e-5
van_genuchten = { alpha = 0.5, n = 1.6, theta_r = 0.05, theta_s = 0.45 }

[geometry]
surface = [[0.0, 30.0], [24.0, 30.0], [54.0, 10.0], [90.0, 10.0]]
base = 0.0
[[geometry.layers]]
material = "silty residual soil"

[water]
source = "seepage"

[seepage]
mesh_size = 4.0
end_time = 172800.0
initial = "steady"
output_interval = 14400.0
initial_step = 60.0
max_step = 3600.0

[[seepage.boundaries]]
part = "left"
y = [0.0, 22.0]
type = "head"
head = 22.0

[[seepage.boundaries]]
part = "surface"
type = "rainfall"

[rainfall]
)";

void check(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "accepted rainfall breaks its promise: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = std::string(base_case) + std::string(reinterpret_cast<const char*>(data), size);
  try {
    const slopelab::core::Case study_case = slopelab::core::read_case_text(text, "fuzz.toml");
    if (!study_case.rainfall) return 0;  // the bytes opened another table and left [rainfall] empty
    const auto& rain = *study_case.rainfall;
    check(!rain.times.empty() && rain.times.size() == rain.intensities.size(), "one intensity per time");
    for (std::size_t i = 0; i < rain.times.size(); ++i) {
      check(std::isfinite(rain.times[i]) && std::isfinite(rain.intensities[i]), "finite points");
      check(rain.intensities[i] >= 0.0, "intensities >= 0");
      if (i > 0) check(rain.times[i] > rain.times[i - 1], "times strictly increasing");
    }
    const double first = rain.times.front(), last = rain.times.back();
    for (int k = -2; k <= 66; ++k) {
      const double time = first + (last - first) * k / 64.0;
      const double intensity = rain.intensity_at(time);
      check(std::isfinite(intensity) && intensity >= 0.0, "intensity_at finite and >= 0");
    }
  } catch (const slopelab::core::CaseError& error) {
    if (std::string(error.what()).find("fuzz.toml") == std::string::npos) std::abort();
  }
  return 0;
}
