#include "fem/seepage/seepage_analysis.h"

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "core/output.h"
#include "core/required_tables.h"
#include "fem/seepage/richards.h"
#include "fem/seepage/richards_distributed.h"
#include "fem/seepage/seepage_output.h"
#include "fem/seepage/gardner.h"
#include "fem/seepage/haverkamp.h"
#include "fem/seepage/van_genuchten.h"

namespace slopelab::fem {

std::shared_ptr<const SoilWaterModel> make_soil_water_model(const core::SoilWaterParameters& parameters) {
  struct Make {
    std::shared_ptr<const SoilWaterModel> operator()(const core::VanGenuchten& p) const {
      return std::make_shared<VanGenuchtenMualem>(p);
    }
    std::shared_ptr<const SoilWaterModel> operator()(const core::GardnerParameters& p) const {
      return std::make_shared<Gardner>(p);
    }
    std::shared_ptr<const SoilWaterModel> operator()(const core::HaverkampParameters& p) const {
      return std::make_shared<Haverkamp>(p);
    }
  };
  return std::visit(Make{}, parameters);
}

namespace {

RichardsProblem problem_from_case(const core::Case& study_case) {
  const std::vector<std::string> problems = core::check_seepage_case(study_case);
  if (!problems.empty()) throw core::CaseError(problems);
  RichardsProblem problem;
  problem.section = &study_case.section;
  problem.settings = *study_case.seepage;
  problem.rainfall = study_case.rainfall;
  if (study_case.water.source == core::WaterSettings::Source::phreatic_surface)
    problem.phreatic_surface = core::Polyline(study_case.water.phreatic_surface);
  for (std::size_t layer = 0; layer < study_case.section.n_layers(); ++layer) {
    const core::Hydraulic hydraulic = study_case.section.layer_material(layer).hydraulic("seepage");
    problem.layers.push_back({hydraulic.conductivity, make_soil_water_model(hydraulic.soil_water)});
  }
  return problem;
}

}  // namespace

namespace {

// What differs between the serial and the distributed solver for the run
// below: global counts, the gathered field and the VTU files.
unsigned int n_cells_of(const RichardsSolver& solver) { return solver.triangulation().n_active_cells(); }
unsigned int n_cells_of(const DistributedRichardsSolver& solver) {
  return solver.triangulation().n_global_active_cells();
}
std::vector<std::array<core::Point, 4>> corners_of(const RichardsSolver& solver) { return cell_corners(solver); }
std::vector<std::array<core::Point, 4>> corners_of(const DistributedRichardsSolver& solver) {
  return solver.all_cell_corners();
}
std::vector<double> cell_values_of(const RichardsSolver& solver) { return lexicographic_cell_values(solver); }
std::vector<double> cell_values_of(const DistributedRichardsSolver& solver) {
  return solver.all_lexicographic_cell_values();
}
double min_pressure_head_of(const RichardsSolver& solver) {
  return *std::min_element(solver.pressure_head().begin(), solver.pressure_head().end());
}
double max_pressure_head_of(const RichardsSolver& solver) {
  return *std::max_element(solver.pressure_head().begin(), solver.pressure_head().end());
}
double min_pressure_head_of(const DistributedRichardsSolver& solver) { return solver.min_pressure_head(); }
double max_pressure_head_of(const DistributedRichardsSolver& solver) { return solver.max_pressure_head(); }

int n_world_ranks() {
  return mpi_initialised() ? static_cast<int>(dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD)) : 1;
}

template <class Solver>
SeepageAnalysisResult run(Solver& solver, const core::Case& study_case, const SeepageRunOptions& options,
                          std::chrono::steady_clock::time_point start) {
  const bool steady = solver.problem().settings.analysis == core::SeepageSettings::Analysis::steady;
  const double water_unit_weight = study_case.water.unit_weight;
  SeepageAnalysisResult result;
  result.steady = steady;
  result.n_cells = n_cells_of(solver);
  result.n_dofs = solver.dof_handler().n_dofs();
  result.degree = study_case.seepage->degree;
  result.field = std::make_unique<SeepagePorePressure>(corners_of(solver), result.degree, water_unit_weight);
  std::optional<SeepageVtuSeries> vtu;
  if (options.vtu_folder) vtu.emplace(*options.vtu_folder, water_unit_weight);
  const bool prints = options.progress && is_output_rank();
  const auto store = [&](double time) {
    if (!result.output_times.empty() && !(time > result.output_times.back())) return;
    std::vector<double> heads = cell_values_of(solver);
    if (options.nan_injection.due(static_cast<long>(result.output_times.size()))) heads[heads.size() / 2] = std::nan("");
    // A NaN or an infinity is never stored, written or handed to the
    // stability analyses as pore pressure.
    const auto bad = std::find_if(heads.begin(), heads.end(), [](double h) { return !std::isfinite(h); });
    if (bad != heads.end())
      throw core::NonFiniteState("seepage state not finite at t = " + std::to_string(time) + " s (after " +
                                 std::to_string(solver.balance().size()) + " time steps): pressure head " +
                                 std::to_string(*bad) + " m at node " + std::to_string(bad - heads.begin()) +
                                 " of " + std::to_string(heads.size()) + " (lexicographic order of the grid)");
    result.output_times.push_back(time);
    result.field->add_snapshot(time, std::move(heads));
    std::vector<double> probe_heads;
    for (const auto& [x, y] : solver.problem().settings.probes)
      probe_heads.push_back(result.field->pressure_head(core::Point{x, y}, time));
    result.probe_pressure_heads.push_back(std::move(probe_heads));
    std::vector<double> water_table;
    for (const double x : solver.problem().settings.water_table_x)
      water_table.push_back(water_table_height(*result.field, study_case.section, x, time));
    result.water_table_heights.push_back(std::move(water_table));
    if (vtu) result.vtu_files.push_back(vtu->write(solver, time));
    if (prints) {
      const auto elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << "  t = " << std::setw(10) << time << " s   steps " << std::setw(6)
                << solver.balance().size() << "   " << std::setprecision(3) << elapsed << " s elapsed\n"
                << std::flush;
    }
  };
  try {
    if (steady) {
      if (solver.problem().phreatic_surface) solver.set_hydrostatic_pressure_head();
      else solver.set_uniform_pressure_head(0.0);
      solver.solve_steady(0.0);
      store(0.0);
    } else {
      solver.apply_initial_condition();
      solver.run_transient(store);
    }
  } catch (const NonConvergence& failure) {
    result.failure = failure.what();
  }
  result.balance = solver.balance();
  result.n_steps = steady ? 0 : result.balance.size();
  for (const StepBalance& step : result.balance) result.n_nonlinear_iterations += step.iterations;
  result.end_time = solver.current_time();
  for (std::size_t entry = 0; entry < solver.problem().settings.boundaries.size(); ++entry)
    result.boundary_inflow.push_back(solver.boundary_inflow_rate(entry));
  result.water_volume = solver.water_volume();
  result.min_pressure_head = min_pressure_head_of(solver);
  result.max_pressure_head = max_pressure_head_of(solver);
  const RichardsLinearSolver::Statistics& statistics = solver.linear_solver_statistics();
  result.linear_solver = statistics.amg_builds == 0 ? "direct"
                          : statistics.amg_fallbacks > 0 ? "cg-amg, then direct (CG did not converge)"
                                                         : "cg-amg";
  result.n_cg_iterations = statistics.cg_iterations;
  result.n_amg_builds = statistics.amg_builds;
  result.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

SeepageAnalysisResult run_seepage_analysis(const core::Case& study_case, const SeepageRunOptions& options) {
  if (!study_case.seepage)
    throw core::missing_table(study_case.path, "seepage", "", "a [seepage] table");
  const auto start = std::chrono::steady_clock::now();
  RichardsProblem problem = problem_from_case(study_case);
  const int n_ranks = n_world_ranks();
  if (n_ranks > 1 || options.distributed) {
    DistributedRichardsSolver solver(std::move(problem), MPI_COMM_WORLD);
    SeepageAnalysisResult result = run(solver, study_case, options, start);
    result.n_mpi_ranks = n_ranks;
    result.distributed = true;
    return result;
  }
  RichardsSolver solver(std::move(problem));
  return run(solver, study_case, options, start);
}

double water_table_height(const SeepagePorePressure& field, const core::Section& section, double x, double time) {
  // Just inside the section at its sides, so that the point locator finds a cell.
  const double width = section.x_max() - section.x_min();
  x = std::clamp(x, section.x_min() + 1e-9 * width, section.x_max() - 1e-9 * width);
  const double bottom = section.base();
  const double top = section.surface_elevation(x);
  const double inset = 1e-9 * (top - bottom);
  const auto head_at = [&](double y) {
    return field.pressure_head(core::Point{x, std::clamp(y, bottom + inset, top - inset)}, time);
  };
  constexpr int n_samples = 1000;
  double above = top;
  if (head_at(above) >= 0.0) return top;
  for (int k = 1; k <= n_samples; ++k) {
    const double y = top - (top - bottom) * k / n_samples;
    if (head_at(y) >= 0.0) {
      double saturated = y;  // ψ >= 0 here, ψ < 0 at `above`
      while (above - saturated > 1e-6) {
        const double middle = 0.5 * (above + saturated);
        (head_at(middle) >= 0.0 ? saturated : above) = middle;
      }
      return 0.5 * (above + saturated);
    }
    above = y;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json to_json(const SeepageAnalysisResult& result) {
  nlohmann::json json;
  json["status"] = result.failure ? "failed" : "converged";
  if (result.failure) json["failure"] = *result.failure;
  json["analysis"] = result.steady ? "steady" : "transient";
  json["n_cells"] = result.n_cells;
  json["n_dofs"] = result.n_dofs;
  json["degree"] = result.degree;
  json["n_steps"] = result.n_steps;
  json["n_nonlinear_iterations"] = result.n_nonlinear_iterations;
  json["end_time_s"] = result.end_time;
  json["elapsed_s"] = result.elapsed_s;
  json["water_volume_m2"] = result.water_volume;
  json["pressure_head_range_m"] = {result.min_pressure_head, result.max_pressure_head};
  json["boundary_inflow_m2_per_s"] = result.boundary_inflow;
  json["output_times_s"] = result.output_times;
  json["vtu_files"] = result.vtu_files;
  if (result.distributed) json["mpi_ranks"] = result.n_mpi_ranks;
  json["linear_solver"] = {{"method", result.linear_solver},
                           {"cg_iterations", result.n_cg_iterations},
                           {"amg_builds", result.n_amg_builds}};
  if (!result.probe_pressure_heads.empty() && !result.probe_pressure_heads.front().empty())
    json["probe_pressure_head_m"] = result.probe_pressure_heads;  // [output time][probe]
  if (!result.water_table_heights.empty() && !result.water_table_heights.front().empty())
    json["water_table_height_m"] = result.water_table_heights;  // [output time][water_table_x]
  if (!result.balance.empty()) {
    const StepBalance& last = result.balance.back();
    double rainfall = 0.0, runoff = 0.0;
    for (const StepBalance& step : result.balance) {
      rainfall += step.rainfall;
      runoff += step.runoff;
    }
    json["mass_balance"] = {{"cumulative_storage_change_m2", last.cumulative_storage_change},
                            {"cumulative_net_inflow_m2", last.cumulative_net_inflow},
                            {"cumulative_relative_error", last.cumulative_relative_error},
                            {"rainfall_m2", rainfall},
                            {"runoff_m2", runoff}};
  }
  return json;
}

std::string mass_balance_csv(const SeepageAnalysisResult& result) {
  core::CsvTable table({"time_s", "step_s", "iterations", "storage_change_m2", "inflow_m2", "outflow_m2",
                        "runoff_m2", "rainfall_m2", "ponded_nodes", "seepage_nodes",
                        "cumulative_relative_error"});
  for (const StepBalance& step : result.balance)
    table.add_row(std::vector<double>{step.time, step.step, static_cast<double>(step.iterations),
                                      step.storage_change, step.inflow, step.outflow, step.runoff,
                                      step.rainfall, static_cast<double>(step.n_ponded_nodes),
                                      static_cast<double>(step.n_seepage_nodes),
                                      step.cumulative_relative_error});
  return table.str();
}

std::string probes_csv(const SeepageAnalysisResult& result, const core::SeepageSettings& settings) {
  std::vector<std::string> columns{"time_s"};
  for (std::size_t p = 0; p < settings.probes.size(); ++p) {
    std::ostringstream name;
    name << "psi_m_at_" << settings.probes[p].first << "_" << settings.probes[p].second;
    columns.push_back(name.str());
  }
  core::CsvTable table(columns);
  for (std::size_t k = 0; k < result.output_times.size() && k < result.probe_pressure_heads.size(); ++k) {
    std::vector<double> row{result.output_times[k]};
    row.insert(row.end(), result.probe_pressure_heads[k].begin(), result.probe_pressure_heads[k].end());
    table.add_row(row);
  }
  return table.str();
}

nlohmann::json write_seepage_outputs(const core::Case& study_case, const SeepageAnalysisResult& result,
                                     const std::filesystem::path& folder) {
  nlohmann::json summary =
      core::summary_header("seepage", study_case.path, study_case.title, study_case.input_json);
  summary["seepage"] = to_json(result);
  if (!is_output_rank()) return summary;
  core::write_file_atomically(folder / "mass_balance.csv", mass_balance_csv(result));
  if (study_case.seepage && !study_case.seepage->probes.empty())
    core::write_file_atomically(folder / "probes.csv", probes_csv(result, *study_case.seepage));
  core::write_file_atomically(folder / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace slopelab::fem
