#include "coupling/comparison.h"

#include <algorithm>

#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "core/figures.h"
#include "core/material_keys.h"
#include "core/output.h"
#include "core/section_json.h"
#include "core/required_tables.h"
#include "coupling/lem_run.h"
#include "coupling/seismic_run.h"
#include "coupling/srm_run.h"
#include "lem/method.h"

namespace slopelab::coupling {

namespace fs = std::filesystem;

namespace {

std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned value = (static_cast<unsigned char>(bytes[i]) << 16) |
                           (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                           static_cast<unsigned char>(bytes[i + 2]);
    for (int shift : {18, 12, 6, 0}) out += alphabet[(value >> shift) & 63];
  }
  if (i < bytes.size()) {
    unsigned value = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) value |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += alphabet[(value >> 18) & 63];
    out += alphabet[(value >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(value >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string read_binary(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// The teaching text for each family of methods, shown above the table.
const char* method_notes =
    "<p>One slope, every available method. All of them define the factor of safety the same way: "
    "the factor F by which c&prime; and tan&phi;&prime; must be divided to bring the slope to "
    "failure.</p><ul>"
    "<li><b>Limit equilibrium</b> (methods of slices) assumes the slip surface (here a circle, "
    "searched for the lowest F) and the sliding mass as a rigid block. The methods differ by what "
    "they assume about the forces between slices: Ordinary ignores them, simplified Bishop keeps "
    "only their horizontal part and moment equilibrium, simplified Janbu force equilibrium "
    "(corrected by f<sub>0</sub>), Spencer and Morgenstern&ndash;Price satisfy both force and "
    "moment equilibrium.</li>"
    "<li><b>FE strength reduction</b> assumes no slip surface: an elasto-plastic finite-element "
    "model is loaded by gravity with the strength divided by trial factors; the FOS is the factor "
    "at which equilibrium can no longer be found (Newton stops converging). The slip surface is "
    "where the collapse mechanism shears.</li>"
    "<li><b>SPH strength reduction</b> does the same with particles (Drucker&ndash;Prager, Bui et "
    "al. 2008): a trial fails when the particles keep moving; the slip surface is the band of "
    "plastic shear strain.</li></ul>"
    "<p>The last columns compare each slip surface with the Bishop circle: the mean distance "
    "between them divided by the slope height H, and the intersection over union (IoU) of the two "
    "sliding masses (1 = the same mass).</p>";

// The seismic table: per LEM method the FOS at lem.seismic_kh (the rows'),
// the yield coefficient, Newmark's displacement and Jibson's estimate.
void seismic_table(std::ostringstream& html, const nlohmann::json& rows, const nlohmann::json& seismic,
                   const nlohmann::json& shaking) {
  html << "<h2>Seismic (limit equilibrium)</h2><p>The yield coefficient k<sub>y</sub> is the horizontal "
       << "pseudo-static coefficient at which the critical surface has FOS = 1 (the search repeated at every k); "
       << "Newmark's rigid block slides while the base acceleration exceeds k<sub>y</sub> g "
       << "(docs/seismic.md).";
  if (seismic.contains("earthquake"))
    html << " Motion: " << core::html_escape(seismic["earthquake"]["description"].get<std::string>()) << ", peak "
         << fixed_decimals(seismic["earthquake"]["peak_horizontal_acceleration_g"].get<double>(), 3) << " g.";
  html << "</p><table><tr><th>method</th><th>FOS (pseudo-static, as in the table above)</th><th>static FOS</th>"
       << "<th>k<sub>y</sub></th><th>Newmark (cm)</th><th>Jibson 2007 (cm)</th></tr>";
  for (const auto& method : seismic["methods"]) {
    const std::string name = method["method"];
    std::string fos = "&ndash;";
    for (const auto& row : rows)
      if (row["analysis"] == "LEM " + name && row["fos"].is_number()) fos = fixed_decimals(row["fos"].get<double>(), 3);
    html << "<tr><td>LEM " << core::html_escape(name) << "</td><td>" << fos << "</td><td>"
         << (method.contains("static_fos") ? fixed_decimals(method["static_fos"].get<double>(), 3) : std::string("&ndash;"))
         << "</td><td>";
    if (method["status"] == "found" || method["status"] == "given")
      html << fixed_decimals(method["yield_coefficient"].get<double>(), 4);
    else
      html << core::html_escape(method["status"].get<std::string>());
    html << "</td><td>"
         << (method.contains("newmark") ? fixed_decimals(100.0 * method["newmark"]["governing_displacement_m"].get<double>(), 2)
                                        : std::string("&ndash;"))
         << "</td><td>"
         << (method.contains("jibson_2007") && method["jibson_2007"].contains("displacement_m")
                 ? fixed_decimals(100.0 * method["jibson_2007"]["displacement_m"].get<double>(), 2)
                 : std::string("&ndash;"))
         << "</td></tr>";
  }
  html << "</table>";
  // The SPH shaking table on the same section and motion: its permanent
  // crest displacement beside Newmark's (a comparison: the block is rigid
  // and slides on one surface, the SPH soil deforms, amplifies the motion
  // and fails progressively).
  if (!shaking.is_null())
    html << "<p>SPH shaking table (the same motion moving base and walls): permanent crest displacement "
         << fixed_decimals(100.0 * shaking["crest_displacement"].get<double>(), 2) << " cm (settlement "
         << fixed_decimals(100.0 * shaking["crest_settlement"].get<double>(), 2) << " cm), toe advance "
         << fixed_decimals(100.0 * shaking["toe_advance"].get<double>(), 2) << " cm, relative to the table.</p>";
}

std::string html_page(const core::Case& study_case, const nlohmann::json& rows, const fs::path& figure,
                      const nlohmann::json& seismic, const nlohmann::json& shaking) {
  std::ostringstream html;
  html << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>slopelab compare</title>"
       << "<style>body{font-family:sans-serif;margin:2em;max-width:64em}table{border-collapse:collapse}"
       << "td,th{border:1px solid #ccc;padding:4px 10px;text-align:right}td:first-child{text-align:left}</style>"
       << "</head><body><h1>" << core::html_escape(study_case.title.empty() ? study_case.path : study_case.title) << "</h1>"
       << method_notes
       << "<table><tr><th>analysis</th><th>FOS</th><th>slip surface</th><th>run time (s)</th>"
       << "<th>FOS / Bishop</th><th>mean distance / H</th><th>IoU</th></tr>";
  for (const auto& row : rows) {
    html << "<tr><td>" << core::html_escape(row["analysis"].get<std::string>()) << "</td>";
    if (!row["fos"].is_number()) {
      html << "<td colspan=\"2\">" << core::html_escape(row.value("status", std::string("no admissible surface"))) << "</td>";
    } else {
      html << "<td>" << fixed_decimals(row["fos"].get<double>(), 3) << "</td><td>";
      if (row.contains("circle"))
        html << "circle x " << fixed_decimals(row["circle"]["x"].get<double>(), 2) << ", y "
             << fixed_decimals(row["circle"]["y"].get<double>(), 2) << ", r " << fixed_decimals(row["circle"]["r"].get<double>(), 2);
      else if (row.contains("surface"))
        html << row["surface"].size() << "-point non-circular surface";
      else if (row.contains("slip_line"))
        html << row["slip_line"].size() << "-point slip line";
      html << "</td>";
    }
    html << "<td>" << fixed_decimals(row["elapsed_s"].get<double>(), 2) << "</td>";
    const nlohmann::json vs = row.value("vs_bishop", nlohmann::json::object());
    auto cell = [&](const char* key, int digits) {
      html << "<td>" << (vs.contains(key) && vs[key].is_number() ? fixed_decimals(vs[key].get<double>(), digits) : "&ndash;")
           << "</td>";
    };
    cell("fos_ratio", 3);
    cell("mean_distance_over_height", 3);
    cell("mass_intersection_over_union", 2);
    html << "</tr>";
  }
  html << "</table>";
  if (!seismic.is_null()) seismic_table(html, rows, seismic, shaking);
  for (const auto& row : rows)
    if (row.contains("vs_bishop") && row["vs_bishop"].contains("status") &&
        row["vs_bishop"]["status"] != "compared")
      html << "<p>" << core::html_escape(row["analysis"].get<std::string>())
           << ": slip surface not compared with the Bishop circle ("
           << core::html_escape(row["vs_bishop"]["status"].get<std::string>())
           << ").</p>";
  if (fs::exists(figure))
    html << "<h2>Slip surfaces and factors of safety</h2><img alt=\"slip surfaces\" style=\"max-width:100%\" "
         << "src=\"data:image/png;base64," << base64(read_binary(figure)) << "\">";
  html << "<p style=\"color:#666\">Written by slopelab " << "compare from " << core::html_escape(study_case.path)
       << "; the numbers are in compare.json and compare.csv, each analysis's own results in its "
       << "sub-folder.</p></body></html>\n";
  return html.str();
}

// The other family of slip surfaces around the case's critical one: for a
// circular search, the global optimisation of non-circular surfaces (Janbu,
// Spencer, Morgenstern–Price); for a non-circular one, an entry–exit circle
// search (every method). The entry and exit ranges span a quarter of the
// critical surface's width on each side of its ends, inside the section.
core::Case counterpart_case(core::Case study_case, const lem::CriticalSurface& critical) {
  core::LemSettings& lem = *study_case.lem;
  const double width = std::abs(critical.entry.x - critical.exit.x);
  const double x_min = study_case.section.x_min(), x_max = study_case.section.x_max();
  auto around = [&](double x) {
    return std::pair{std::max(x_min, x - 0.25 * width), std::min(x_max, x + 0.25 * width)};
  };
  const auto entry = around(critical.entry.x), exit = around(critical.exit.x);
  if (lem.circular()) {
    lem.search_kind = core::LemSettings::SearchKind::optimise;
    lem.optimise.entry_min = entry.first, lem.optimise.entry_max = entry.second;
    lem.optimise.exit_min = exit.first, lem.optimise.exit_max = exit.second;
    lem.methods = {"janbu", "spencer", "morgenstern-price"};
  } else {
    lem.search_kind = core::LemSettings::SearchKind::entry_exit;
    lem.entry_exit.entry_min = entry.first, lem.entry_exit.entry_max = entry.second;
    lem.entry_exit.exit_min = exit.first, lem.entry_exit.exit_max = exit.second;
    lem.methods = {"ordinary", "bishop", "janbu", "spencer", "morgenstern-price"};
  }
  lem.probabilistic.reset();
  return study_case;
}

// One LEM method's critical surface as a row of the comparison.
nlohmann::json lem_row(const std::string& label, const std::string& method, const lem::CriticalSurface& critical,
                       double elapsed) {
  nlohmann::json row = lem::surface_json(critical);
  row.update({{"analysis", label}, {"solver", "lem"}, {"method", method}, {"elapsed_s", elapsed}});
  return row;
}

// Every method of slices, each timed on its own search; `bishop_critical`
// receives Bishop's critical circle (what the SRM slip lines are compared
// with, so that they need no search of their own).
nlohmann::json lem_rows(core::Case study_case, const core::PorePressureField& water, const fs::path& folder,
                        bool quiet, std::optional<lem::CriticalSurface>& bishop_critical) {
  nlohmann::json rows = nlohmann::json::array();
  lem::LemAnalysisResult combined;
  const bool circular = study_case.lem->circular();
  for (const auto& [method, factory] : lem::method_table()) {
    // Ordinary and Bishop assume a circle: not run on a non-circular surface.
    if (!circular && (method == "ordinary" || method == "bishop")) continue;
    study_case.lem->methods = {method};
    const auto start = std::chrono::steady_clock::now();
    lem::LemAnalysisResult result = run_lem(study_case, water);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto& critical = result.critical.front();
    rows.push_back(lem_row("LEM " + method, method, critical, elapsed));
    if (method == "bishop") bishop_critical = critical;
    combined.critical.push_back(critical);
    combined.circles_evaluated += result.circles_evaluated;
    combined.geometry_rejections = result.geometry_rejections;
    combined.mirrored = result.mirrored;
    combined.elapsed_s += result.elapsed_s;
    for (auto& warning : result.warnings) combined.warnings.push_back(warning);
  }
  // The LEM outputs of all methods together (lem.png draws every circle).
  write_lem_outputs(study_case, combined, folder, quiet);
  // The other family side by side: non-circular minima next to the
  // circles, or circles next to the non-circular surfaces.
  const lem::CriticalSurface* reference = nullptr;
  for (const lem::CriticalSurface& critical : combined.critical)
    if (critical.fos > 0.0 && (!reference || critical.fos < reference->fos)) reference = &critical;
  if (reference) {
    const core::Case other = counterpart_case(study_case, *reference);
    const std::string family = other.lem->circular() ? "circular" : "non-circular";
    const auto start = std::chrono::steady_clock::now();
    try {
      const lem::LemAnalysisResult result = run_lem(other, water);
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      for (const lem::CriticalSurface& critical : result.critical)
        rows.push_back(lem_row("LEM " + critical.method + " (" + family + ")", critical.method, critical,
                               elapsed / static_cast<double>(result.critical.size())));
      write_lem_outputs(other, result, folder / ("lem-" + family), quiet);
    } catch (const core::CaseError&) {
      // No admissible surface of the other family near the critical one: nothing to show.
    }
  }
  const nlohmann::json* bishop = nullptr;
  for (const auto& row : rows)
    if (row["method"] == "bishop" && row["fos"].is_number()) bishop = &row;
  if (bishop) {
    const double bishop_fos = (*bishop)["fos"].get<double>();
    for (auto& row : rows)
      if (row["fos"].is_number()) row["vs_bishop"] = {{"fos_ratio", row["fos"].get<double>() / bishop_fos}};
  }
  return rows;
}

// A strength-reduction summary (`slopelab srm`'s summary.json "srm") as a row.
nlohmann::json srm_row(const std::string& label, const std::string& solver, const nlohmann::json& srm) {
  nlohmann::json row{{"analysis", label},
                     {"solver", solver},
                     {"method", "srm"},
                     {"fos", srm.at("fos")},
                     {"bracket", {srm.at("stable_factor"), srm.at("failing_factor")}},
                     {"trials", srm.at("trials").size()},
                     {"slip_line", srm.at("slip_line")},
                     {"elapsed_s", srm.at("elapsed_s")}};
  if (srm.contains("lem_comparison")) {
    const nlohmann::json& lem = srm["lem_comparison"];
    nlohmann::json vs{{"status", lem.value("status", std::string("compared"))}};
    if (lem.contains("lem_fos")) vs["fos_ratio"] = srm["fos"].get<double>() / lem["lem_fos"].get<double>();
    for (const char* key : {"mean_distance_over_height", "max_distance_over_height", "mass_intersection_over_union"})
      if (lem.contains(key)) vs[key] = lem[key];
    row["vs_bishop"] = vs;
  }
  return row;
}

std::string compare_csv(const nlohmann::json& rows) {
  core::CsvTable table({"analysis", "solver", "fos", "elapsed_s", "fos_over_bishop", "mean_distance_over_height",
                        "mass_intersection_over_union"});
  auto number = [](const nlohmann::json& value) {
    if (!value.is_number()) return std::string();
    std::ostringstream out;
    out << std::setprecision(10) << value.get<double>();
    return out.str();
  };
  for (const auto& row : rows) {
    const nlohmann::json vs = row.value("vs_bishop", nlohmann::json::object());
    table.add_row(std::vector<std::string>{
        row["analysis"].get<std::string>(), row["solver"].get<std::string>(), number(row["fos"]),
        number(row["elapsed_s"]), number(vs.value("fos_ratio", nlohmann::json())),
        number(vs.value("mean_distance_over_height", nlohmann::json())),
        number(vs.value("mass_intersection_over_union", nlohmann::json()))});
  }
  return table.str();
}

// Which solvers a case can run, and why not.
struct SolverAvailability {
  bool available = false;
  std::string requirement;  // what the case needs, for the error when asked for anyway
};

SolverAvailability fem_availability(const core::Case& study_case) {
  SolverAvailability result{true, "an [srm] table and youngs_modulus, poisson_ratio, cohesion and "
                                  "friction_angle on every material"};
  if (!study_case.srm) result.available = false;
  for (std::size_t layer = 0; layer < study_case.section.n_layers(); ++layer)
    if (!core::missing_elastoplastic_keys(study_case.section.layer_material(layer)).empty()) result.available = false;
  return result;
}

SolverAvailability availability(const core::Case& study_case, const std::string& solver) {
  if (solver == "lem") return {study_case.lem.has_value(), "a [lem] table with a [lem.search]"};
  if (solver == "fem") return fem_availability(study_case);
  if (solver == "sph")
    return {study_case.sph.has_value() && (study_case.srm.has_value() || study_case.earthquake.has_value()),
            "an [sph] table, and an [srm] table (its [srm.sph] for the trials) or an [earthquake] table"};
  return {false, "a solver the compare command knows (lem, fem, sph)"};
}

}  // namespace

std::string fixed_decimals(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

std::vector<std::string> comparison_solvers(const core::Case& study_case, const std::vector<std::string>& asked) {
  std::vector<std::string> chosen;
  std::vector<std::string> problems;
  const std::vector<std::string> all{"lem", "fem", "sph"};
  for (const std::string& solver : asked.empty() ? all : asked) {
    const SolverAvailability state = availability(study_case, solver);
    if (state.available)
      chosen.push_back(solver);
    else if (!asked.empty())
      problems.push_back(study_case.path + ":1:1: compare --solvers " + solver + ": the case lacks what it needs (" +
                         state.requirement + ")");
  }
  if (!study_case.lem)
    problems.push_back(core::missing_table_message(
        study_case.path, "lem", "`slopelab compare`",
        "a [lem] table with a [lem.search]: every comparison is made against the LEM's critical circle"));
  if (!problems.empty()) throw core::CaseError(problems);
  return chosen;
}

nlohmann::json run_comparison(const core::Case& study_case, const WaterField& water,
                              const std::vector<std::string>& solvers, const fs::path& folder,
                              const RunSettings& run, bool quiet) {
  fs::create_directories(folder);
  std::optional<lem::CriticalSurface> bishop;
  nlohmann::json rows = lem_rows(study_case, *water, folder, quiet, bishop);
  const lem::CriticalSurface* bishop_critical = bishop ? &*bishop : nullptr;
  const bool progress = run.progress;
  RunSettings fem_run = run;
  fem_run.figure = false;
  for (const std::string& solver : solvers) {
    if (solver == "fem") {
      if (progress) std::cout << "FE strength reduction ...\n" << std::flush;
      const nlohmann::json summary = run_fem_srm(study_case, water, folder / "fem-srm", fem_run, bishop_critical);
      rows.push_back(srm_row("FE SRM (" + study_case.srm->fem.model + ")", "fem", summary["srm"]));
    } else if (solver == "sph" && study_case.srm) {
      if (progress) std::cout << "SPH strength reduction ...\n" << std::flush;
      const nlohmann::json summary = run_sph_srm(study_case, water, folder / "sph-srm", run, bishop_critical);
      rows.push_back(srm_row("SPH SRM (Drucker-Prager)", "sph", summary["srm"]));
    }
  }
  // [seismic] or [earthquake]: k_y and Newmark per method, with the same water.
  nlohmann::json seismic;
  if (study_case.seismic || study_case.earthquake) {
    if (progress) std::cout << "Yield coefficients and Newmark ...\n" << std::flush;
    seismic = run_lem_seismic(study_case, *water, folder / "seismic", quiet).summary["seismic"];
  }
  // With the SPH solver and a motion: the shaking table on the same section
  // (dry soil only, as `seismic --solver sph`).
  nlohmann::json shaking;
  const bool with_sph = std::find(solvers.begin(), solvers.end(), "sph") != solvers.end();
  if (with_sph && study_case.earthquake && study_case.water.source == core::WaterSettings::Source::dry) {
    if (progress) std::cout << "SPH shaking table ...\n" << std::flush;
    RunSettings shaking_run = run;
    shaking_run.checkpoint = false;
    shaking_run.resume = false;
    shaking = run_sph_seismic(study_case, folder / "sph-shaking", shaking_run).summary["shaking_table"];
  }
  nlohmann::json summary = core::summary_header("compare", study_case.path, study_case.title, study_case.input_json);
  summary["compare"] = rows;
  if (!seismic.is_null()) summary["seismic"] = seismic;
  if (!shaking.is_null()) summary["shaking_table"] = shaking;
  summary["solvers"] = solvers;
  // Every analysis above used this one field: a seepage source ran once.
  summary["water"] = water.summary();
  summary["section"] = core::section_json(study_case);
  core::write_file_atomically(folder / "compare.csv", compare_csv(rows));
  core::write_file_atomically(folder / "compare.json", summary.dump(2) + "\n");
  const bool drawn = core::draw_figure("plot_compare.py", folder, quiet) == core::FigureStatus::drawn;
  summary["figure_drawn"] = drawn;
  core::write_file_atomically(folder / "compare.json", summary.dump(2) + "\n");
  core::write_file_atomically(folder / "compare.html", html_page(study_case, rows, folder / "compare.png", seismic, shaking));
  return summary;
}

}  // namespace slopelab::coupling
