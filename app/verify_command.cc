#include "app/verify_command.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/footing_command.h"
#include "app/lem_command.h"
#include "app/srm_command.h"
#include "core/output.h"
#include "core/version.h"
#include "coupling/verification.h"
#include "fem/seepage_analysis.h"
#include "sph/runout.h"

namespace slopelab::app {

namespace fs = std::filesystem;

namespace {

// The solvers `verify` can run; FE and SPH join here as they are built.
std::map<std::string, coupling::SolverRunner> solver_runners() {
  std::map<std::string, coupling::SolverRunner> runners;
  runners["lem"] = [](const core::Case& study_case, const fs::path& output) {
    const lem::LemAnalysisResult result = run_lem_for_case(study_case);
    write_lem_outputs(study_case, result, output, true);
    std::vector<coupling::ComputedValue> values;
    for (const auto& critical : result.critical)
      if (critical.fos > 0.0) values.push_back({critical.method, "fos", critical.fos});
    return values;
  };
  runners["fem"] = [](const core::Case& study_case, const fs::path& output) {
    std::vector<coupling::ComputedValue> values;
    if (study_case.seepage) {
      fem::SeepageRunOptions options;
      options.vtu_folder = output;
      const fem::SeepageAnalysisResult result = fem::run_seepage_analysis(study_case, options);
      if (result.failure) throw std::runtime_error(*result.failure);
      for (std::size_t i = 0; i < result.boundary_inflow.size(); ++i)
        values.push_back({"seepage", "boundary_inflow_" + std::to_string(i), result.boundary_inflow[i]});
      values.push_back({"seepage", "water_volume", result.water_volume});
      if (!result.balance.empty() && result.balance.back().cumulative_net_inflow != 0.0)
        values.push_back({"seepage", "mass_balance_ratio",
                          result.balance.back().cumulative_storage_change / result.balance.back().cumulative_net_inflow});
      // Pressure head at [seepage] probe p at each output time t (s): "pressure_head_p<p>_t<t>".
      for (std::size_t k = 0; k < result.probe_pressure_heads.size(); ++k)
        for (std::size_t p = 0; p < result.probe_pressure_heads[k].size(); ++p)
          values.push_back({"seepage",
                            "pressure_head_p" + std::to_string(p) + "_t" +
                                std::to_string(std::lround(result.output_times[k])),
                            result.probe_pressure_heads[k][p]});
    }
    if (study_case.srm) {
      const nlohmann::json summary = run_fem_srm(study_case, output, false);
      values.push_back({"srm", "fos", summary["srm"]["fos"].get<double>()});
    }
    if (study_case.footing) {
      const nlohmann::json summary = run_fem_footing(study_case, output, false, false);
      values.push_back({"footing", "q_u", summary["footing"]["q_u_kPa"].get<double>()});
      for (const auto& [name, value] : summary["footing"]["normalised"].items())
        values.push_back({"footing", name, value.get<double>()});
    }
    return values;
  };
  runners["sph"] = [](const core::Case& study_case, const fs::path&) {
    const sph::RunoutResult result = sph::run_runout(study_case, {});
    return std::vector<coupling::ComputedValue>{
        {"", "runout_distance", result.runout_distance},
        {"", "final_height", result.final_height},
        {"", "max_displacement", result.max_displacement}};
  };
  return runners;
}

std::string format(const nlohmann::json& value, int precision) {
  if (!value.is_number()) return "–";
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value.get<double>();
  return out.str();
}

// Markdown and HTML tables of the report, one row per check, a figure per case.
void write_reports(const nlohmann::json& report, const fs::path& folder) {
  std::ostringstream markdown, html;
  markdown << "# Verification report (suite: " << report["suite"].get<std::string>() << ")\n\n"
           << "| case | solver | method | quantity | value | reference | error | tolerance | pass | source |\n"
           << "|---|---|---|---|---|---|---|---|---|---|\n";
  html << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>slopelab verification</title>"
       << "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
       << "td,th{border:1px solid #ccc;padding:4px 8px}.fail{background:#fdd}.pass{background:#dfd}</style>"
       << "</head><body><h1>Verification report (suite: " << report["suite"].get<std::string>()
       << ")</h1><table><tr><th>case</th><th>solver</th><th>method</th><th>quantity</th><th>value</th>"
       << "<th>reference</th><th>error</th><th>tolerance</th><th>pass</th><th>source</th></tr>";
  std::vector<std::string> figures;
  for (const auto& row : report["cases"]) {
    const std::string error = row["relative_error"].is_number()
                                  ? format(100.0 * row["relative_error"].get<double>(), 2) + " %"
                                  : row.value("status", "");
    const bool pass = row["pass"].get<bool>();
    markdown << "| " << row["case"].get<std::string>() << " | " << row["solver"].get<std::string>()
             << " | " << row["method"].get<std::string>() << " | " << row["quantity"].get<std::string>()
             << " | " << format(row["value"], 4) << " | " << format(row["reference"], 4) << " | "
             << error << " | " << format(100.0 * row["tolerance"].get<double>(), 1) << " % | "
             << (pass ? "yes" : "**no**") << " | " << row["source"].get<std::string>() << " |\n";
    html << "<tr class=\"" << (pass ? "pass" : "fail") << "\"><td>" << row["case"].get<std::string>()
         << "</td><td>" << row["solver"].get<std::string>() << "</td><td>"
         << row["method"].get<std::string>() << "</td><td>" << row["quantity"].get<std::string>()
         << "</td><td>" << format(row["value"], 4) << "</td><td>" << format(row["reference"], 4)
         << "</td><td>" << error << "</td><td>" << format(100.0 * row["tolerance"].get<double>(), 1)
         << " %</td><td>" << (pass ? "yes" : "no") << "</td><td>" << row["source"].get<std::string>()
         << "</td></tr>";
    const std::string figure = row["case"].get<std::string>() + "/" + row["solver"].get<std::string>() + "/lem.png";
    if (fs::exists(folder / figure) && std::find(figures.begin(), figures.end(), figure) == figures.end())
      figures.push_back(figure);
  }
  html << "</table>";
  markdown << "\n";
  for (const std::string& figure : figures) {
    markdown << "![" << figure << "](" << figure << ")\n\n";
    html << "<h2>" << figure << "</h2><img src=\"" << figure << "\" style=\"max-width:100%\">";
  }
  html << "</body></html>\n";
  core::write_file_atomically(folder / "verification.md", markdown.str());
  core::write_file_atomically(folder / "verification.html", html.str());
}

}  // namespace

int run_verify(const VerifyOptions& options) {
  // deal.II (FE cases) needs MPI initialised for the whole run.
  const fem::MpiSession mpi_session;
  coupling::VerificationOptions harness;
  harness.suite = options.suite;
  harness.cases_root = options.cases_root.empty()
                           ? fs::path(slopelab::source_dir) / "benchmarks" / "verification"
                           : fs::path(options.cases_root);
  harness.output = options.output_dir;
  const nlohmann::json report = coupling::run_verification(harness, solver_runners());
  core::write_file_atomically(harness.output / "verification.json", report.dump(2) + "\n");
  write_reports(report, harness.output);
  int n_failed = 0;
  for (const auto& row : report["cases"]) n_failed += row["pass"].get<bool>() ? 0 : 1;
  if (options.json) {
    std::cout << report.dump(2) << "\n";
  } else if (!options.quiet) {
    for (const auto& row : report["cases"])
      std::cout << "  " << (row["pass"].get<bool>() ? "pass" : "FAIL") << "  " << std::left
                << std::setw(16) << row["case"].get<std::string>() << std::setw(5)
                << row["solver"].get<std::string>() << std::setw(19) << row["method"].get<std::string>()
                << format(row["value"], 4) << " vs " << format(row["reference"], 4) << "\n";
    std::cout << report["cases"].size() - n_failed << " of " << report["cases"].size()
              << " checks pass. Report: " << (harness.output / "verification.html").string() << "\n";
  }
  return n_failed == 0 ? 0 : 1;
}

}  // namespace slopelab::app
