#pragma once
// The human-readable verification reports of `slopelab verify`, from the
// report that run_verification returns (coupling/verification.h).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace slopelab::coupling {

// A value of the report with `digits` decimals (in scientific notation when
// those would show fewer than two significant digits), "–" when it is not a number
// (a failed run), as the reports and the command's terminal table print it.
std::string report_number(const nlohmann::json& value, int digits);

// Writes verification.md and verification.html into `folder` (atomically):
// per case, one row per published value (method, quantity, reference,
// source, in the order of reference.json) with what each solver (LEM, FE,
// SPH) computed for it, its error and pass or fail, then the figures the
// solvers drew for the case (<case>/<solver>/*.png).
void write_verification_reports(const nlohmann::json& report, const std::filesystem::path& folder);

}  // namespace slopelab::coupling
