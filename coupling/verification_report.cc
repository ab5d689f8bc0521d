#include "coupling/verification_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "core/output.h"

namespace slopelab::coupling {

namespace fs = std::filesystem;

std::string report_number(const nlohmann::json& value, int digits) {
  if (!value.is_number()) return "–";
  // Fixed decimals, unless they would show fewer than two significant
  // digits of a value that is not zero (a displacement of 2e-5 m is not
  // "0.0000").
  const double number = value.get<double>();
  std::ostringstream out;
  if (number != 0.0 && std::abs(number) < std::pow(10.0, 1 - digits))
    out << std::scientific << std::setprecision(std::max(1, digits - 1)) << number;
  else
    out << std::fixed << std::setprecision(digits) << number;
  return out.str();
}

namespace {


std::string error_text(const nlohmann::json& row) {
  return row["relative_error"].is_number() ? report_number(100.0 * row["relative_error"].get<double>(), 2) + " %"
                                           : row.value("status", "");
}

// The figures each solver drew for a case (PNG files in <case>/<solver>/).
std::vector<std::string> case_figures(const fs::path& folder, const std::string& name) {
  std::vector<std::string> figures;
  if (!fs::is_directory(folder / name)) return figures;
  for (const auto& solver : fs::directory_iterator(folder / name)) {
    if (!solver.is_directory()) continue;
    for (const auto& file : fs::directory_iterator(solver.path()))
      if (file.path().extension() == ".png")
        figures.push_back(name + "/" + solver.path().filename().string() + "/" + file.path().filename().string());
  }
  std::sort(figures.begin(), figures.end());
  return figures;
}

}  // namespace

void write_verification_reports(const nlohmann::json& report, const fs::path& folder) {
  const std::vector<std::string> solvers{"lem", "fem", "sph"};
  std::ostringstream markdown, html;
  int n_pass = 0, n_checks = 0;
  for (const auto& row : report["cases"]) {
    ++n_checks;
    n_pass += row["pass"].get<bool>() ? 1 : 0;
  }
  markdown << "# Verification report (suite: " << report["suite"].get<std::string>() << ")\n\n"
           << n_pass << " of " << n_checks << " checks pass.\n\n";
  html << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>slopelab verification</title>"
       << "<style>body{font-family:sans-serif;margin:2em;max-width:72em}table{border-collapse:collapse}"
       << "td,th{border:1px solid #ccc;padding:4px 8px}.fail{background:#fdd}.pass{background:#dfd}</style>"
       << "</head><body><h1>Verification report (suite: " << core::html_escape(report["suite"].get<std::string>()) << ")</h1><p>"
       << n_pass << " of " << n_checks << " checks pass.</p>";
  std::vector<std::string> names;
  for (const auto& row : report["cases"])
    if (std::find(names.begin(), names.end(), row["case"].get<std::string>()) == names.end())
      names.push_back(row["case"].get<std::string>());
  for (const std::string& name : names) {
    markdown << "## " << name << "\n\n| method | quantity | reference | LEM | FE | SPH | tolerance | source |\n"
             << "|---|---|---|---|---|---|---|---|\n";
    html << "<h2>" << core::html_escape(name) << "</h2><table><tr><th>method</th><th>quantity</th><th>reference</th><th>LEM</th>"
         << "<th>FE</th><th>SPH</th><th>tolerance</th><th>source</th></tr>";
    // One row per published value (method, quantity, reference, source), in
    // the order of reference.json; a column per solver checked against it.
    auto same_reference = [](const nlohmann::json& a, const nlohmann::json& b) {
      return a["method"] == b["method"] && a["quantity"] == b["quantity"] && a["reference"] == b["reference"] &&
             a["source"] == b["source"];
    };
    std::vector<const nlohmann::json*> keys;
    for (const auto& row : report["cases"])
      if (row["case"] == name &&
          std::none_of(keys.begin(), keys.end(), [&](const nlohmann::json* key) { return same_reference(*key, row); }))
        keys.push_back(&row);
    for (const nlohmann::json* key : keys) {
      const std::string method = (*key)["method"].get<std::string>();
      const std::string quantity = (*key)["quantity"].get<std::string>();
      const nlohmann::json* first = nullptr;
      std::ostringstream md_cells, html_cells;
      for (const std::string& solver : solvers) {
        const nlohmann::json* found = nullptr;
        for (const auto& row : report["cases"])
          if (row["case"] == name && row["solver"] == solver && same_reference(row, *key)) found = &row;
        if (!found) {
          md_cells << " | ";
          html_cells << "<td></td>";
          continue;
        }
        if (!first) first = found;
        const bool pass = (*found)["pass"].get<bool>();
        md_cells << " | " << report_number((*found)["value"], 4) << " (" << error_text(*found) << (pass ? ")" : ", **fail**)");
        html_cells << "<td class=\"" << (pass ? "pass" : "fail") << "\">" << report_number((*found)["value"], 4) << " ("
                   << error_text(*found) << ")</td>";
      }
      const nlohmann::json& row = *first;
      const std::string tolerance = row.value("tolerance_kind", std::string("relative")) == "relative"
                                        ? report_number(100.0 * row["tolerance"].get<double>(), 1) + " %"
                                        : report_number(row["tolerance"], 4);
      markdown << "| " << method << " | " << quantity << " | " << report_number(row["reference"], 4) << md_cells.str()
               << " | " << tolerance << " | " << row["source"].get<std::string>() << " |\n";
      html << "<tr><td>" << core::html_escape(method) << "</td><td>" << core::html_escape(quantity) << "</td><td>"
           << report_number(row["reference"], 4) << "</td>" << html_cells.str() << "<td>" << tolerance << "</td><td>"
           << core::html_escape(row["source"].get<std::string>()) << "</td></tr>";
    }
    html << "</table>";
    markdown << "\n";
    for (const std::string& figure : case_figures(folder, name)) {
      markdown << "![" << figure << "](" << figure << ")\n\n";
      html << "<p><img alt=\"" << core::html_escape(figure) << "\" src=\"" << core::html_escape(figure)
           << "\" style=\"max-width:100%\"></p>";
    }
  }
  html << "</body></html>\n";
  core::write_file_atomically(folder / "verification.md", markdown.str());
  core::write_file_atomically(folder / "verification.html", html.str());
}

}  // namespace slopelab::coupling
