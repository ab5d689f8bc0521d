// Fuzzing harness: the rainfall of a seepage case. The bytes are the body
// of the [rainfall] table (hyetograph, interpolation, anything else) of the
// reduced rain example (examples/rain-slope-quick.toml) without the tables
// after it. The reader must accept it or throw core::CaseError; an accepted hyetograph
// must hold what docs/case-file.md promises: times strictly increasing,
// intensities finite and >= 0, and so every intensity the solver asks for
// finite and >= 0.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "core/case.h"

namespace {

// The reduced rain example up to its [rainfall] table: a transient seepage
// case with a rainfall boundary on the whole ground surface.
std::string base_case() {
  std::ifstream in(std::string(SLOPELAB_SOURCE_DIR) + "/examples/rain-slope-quick.toml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string example = text.str();
  const auto rainfall = example.find("\n[rainfall]\n");
  if (rainfall == std::string::npos) std::abort();
  return example.substr(0, rainfall) + "\n[rainfall]\n";
}

void check(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "accepted rainfall breaks its promise: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base = base_case();
  const std::string text = base + std::string(reinterpret_cast<const char*>(data), size);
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
