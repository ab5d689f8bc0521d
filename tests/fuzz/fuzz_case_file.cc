// Fuzzing harness: any bytes as a case file (TOML → core::Case, every
// section). The reader must either return a Case or throw core::CaseError,
// whose messages name the file and line; anything else — a crash, a
// sanitizer report, another exception (the program would end with exit 1
// and no line to fix), or an empty message — is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

#include "core/case.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const slopelab::core::Case study_case = slopelab::core::read_case_text(text, "fuzz.toml");
    // What every command does next with a case: its input echoed as JSON
    // (the summaries' and the checkpoints' fingerprint).
    if (study_case.input_json.empty()) std::abort();
  } catch (const slopelab::core::CaseError& error) {
    if (std::string(error.what()).find("fuzz.toml") == std::string::npos) {
      std::fprintf(stderr, "a case error that does not name the file: %s\n", error.what());
      std::abort();
    }
  }
  return 0;
}
