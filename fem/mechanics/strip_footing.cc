#include "fem/mechanics/strip_footing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <deal.II/base/mpi.h>

#include "core/checkpoint.h"
#include "fem/mechanics/checkpoint_part.h"
#include "fem/mechanics/elastoplastic_solver.h"
#include "fem/mechanics/mechanism_refinement.h"

namespace slopelab::fem {

namespace {

using Clock = std::chrono::steady_clock;

std::string format(double value, int precision = 4) {
  std::ostringstream out;
  out << std::setprecision(precision) << value;
  return out.str();
}

// Marks an FE footing checkpoint.
constexpr core::CheckpointFormat fe_footing_checkpoint_format{"slopelab FE footing checkpoint\n", 2,
                                                              "slopelab FE footing checkpoint"};

bool is_surface_vertex(const core::Section& section, double x, double tolerance) {
  for (const core::Point& vertex : section.surface().vertices())
    if (std::abs(vertex.x - x) <= tolerance) return true;
  return false;
}

}  // namespace

BearingCapacityReading read_bearing_capacity(const std::vector<FootingCurvePoint>& curve, double width,
                                             const std::string& criterion, double settlement_ratio) {
  std::vector<core::LoadSettlementPoint> points;
  points.reserve(curve.size());
  for (const FootingCurvePoint& point : curve) points.push_back({point.settlement, point.pressure});
  return core::read_bearing_capacity(points, width, criterion, settlement_ratio);
}

namespace {

// Gravity and the surcharge (the footing nodes free), then the settlement
// steps: result's curve, bearing capacity, stop reason (this pass) and
// iteration counts (added). No equilibrium under gravity, or not one
// settlement step, is std::runtime_error.
void push_footing(ElastoplasticSolver& solver, const core::Case& study_case, const FootingOptions& options,
                  int pass, FootingResult& result) {
  const core::FootingSettings& settings = *study_case.footing;
  result.curve.clear();
  result.stop_reason.clear();
  // The checkpoint of this rank after every converged step: the curve and
  // the iteration counts so far, then the solver's committed state. A
  // resumed run reads it instead of the gravity step and the steps done.
  // Every rank must find its part to resume (all ranks decide alike).
  const CheckpointPart part = checkpoint_part(options.checkpoint_file, options.resume, solver.n_ranks());
  auto write_checkpoint = [&](int step) {
    core::CheckpointWriter writer;
    writer.put<std::uint64_t>(core::case_fingerprint(study_case.input_json));
    writer.put<std::int32_t>(step);
    writer.put_vector(result.curve);
    writer.put<std::int32_t>(result.newton_iterations);
    writer.put<std::int32_t>(result.elastic_iterations);
    solver.write_state(writer);
    core::write_checkpoint_file(part.path, writer, fe_footing_checkpoint_format);
    ++result.checkpoints_written;
    if (options.stop_after_checkpoints > 0 && result.checkpoints_written >= options.stop_after_checkpoints)
      throw core::CheckpointInterrupted("stopped after checkpoint " + std::to_string(result.checkpoints_written) +
                                        " at step " + std::to_string(step));
  };
  int first_step = 1;
  if (part.resuming) {
    core::CheckpointReader reader = core::read_checkpoint_file(part.path, fe_footing_checkpoint_format);
    try {
      if (reader.get<std::uint64_t>() != core::case_fingerprint(study_case.input_json))
        throw core::CheckpointError("it was written for another case or other [footing] settings");
      first_step = reader.get<std::int32_t>() + 1;
      result.curve = reader.get_vector<FootingCurvePoint>();
      result.newton_iterations = reader.get<std::int32_t>();
      result.elastic_iterations = reader.get<std::int32_t>();
      solver.read_state(reader);
      if (!reader.at_end()) throw core::CheckpointError("trailing data");
      if (result.curve.size() != static_cast<std::size_t>(first_step))
        throw core::CheckpointError("a curve of " + std::to_string(result.curve.size()) + " points at step " +
                                    std::to_string(first_step - 1));
    } catch (const core::CheckpointError& error) {
      throw core::CheckpointError("cannot resume from " + part.path.string() + ": " + error.what());
    }
    result.resumed_from = result.curve.back().settlement;
  } else {
    const LoadPathResult gravity = solver.advance({1.0, 0.0}, settings.fem.load_steps);
    result.newton_iterations += gravity.n_iterations;
    result.elastic_iterations += gravity.n_elastic_iterations;
    if (!gravity.converged)
      throw std::runtime_error("strip footing: no equilibrium under gravity and the surcharge before the footing "
                               "was pushed: " + gravity.failure);
    result.curve.push_back({0.0, result.surcharge, gravity.n_iterations, gravity.n_cutbacks});
  }

  // Settlement steps; the model's footing carries model_width of B.
  const double model_width = result.footing_x_max - result.footing_x_min;
  if (options.curve_changed) options.curve_changed(result.curve);
  for (int step = first_step; step <= settings.steps; ++step) {
    const double settlement = settings.settlement * step / settings.steps;
    const LoadPathResult path = solver.advance({1.0, settlement}, 1);
    result.newton_iterations += path.n_iterations;
    result.elastic_iterations += path.n_elastic_iterations;
    if (!path.converged) {
      result.stop_reason = path.failure;
      break;
    }
    const double pressure = result.surcharge + solver.footing_force() / model_width;
    result.curve.push_back({settlement, pressure, path.n_iterations, path.n_cutbacks});
    if (options.curve_changed) options.curve_changed(result.curve);
    if (part.enabled()) write_checkpoint(step);
    if (options.progress)
      std::cout << "  s = " << std::fixed << std::setprecision(4) << settlement << " m  q = " << std::setprecision(2)
                << pressure / 1e3 << " kPa  " << path.n_iterations << " iterations, " << path.n_cutbacks
                << " cut-backs\n"
                << std::defaultfloat;
    if (options.progress && path.n_cutbacks > 0) {
      // Where Newton struggled: the residuals of each attempted increment.
      for (const IncrementLog& attempt : path.increments) {
        std::cout << "    " << (attempt.converged ? "converged" : "cut back ") << ", relative residual:";
        for (double r : attempt.residual_history) std::cout << " " << std::setprecision(2) << r;
        std::cout << std::defaultfloat << "\n";
      }
    }
  }
  result.reached_final_settlement = result.stop_reason.empty();
  if (!result.reached_final_settlement)
    result.warnings.push_back((settings.fem.adaptive_refinements > 0 ? "pass " + std::to_string(pass) + ": " : std::string()) +
                              "the solver found no equilibrium beyond s = " + format(result.curve.back().settlement) +
                              " m (" + result.stop_reason + "); the curve ends there");
  if (result.curve.size() < 2)
    throw std::runtime_error("strip footing: not one settlement step converged: " + result.stop_reason);
  result.bearing_capacity =
      read_bearing_capacity(result.curve, settings.width, settings.criterion, settings.settlement_ratio);
}

}  // namespace

FootingResult run_strip_footing(const core::Case& study_case, const core::PorePressureField& water,
                                const FootingOptions& options) {
  const auto start = Clock::now();
  const core::FootingSettings& settings = *study_case.footing;
  const core::Section& section = study_case.section;
  const double width = settings.width;
  FootingResult result;

  // Where the footing lies in the model.
  const double tolerance = 1e-6 * std::max(1.0, section.x_max() - section.x_min());
  result.half_model = !settings.centre_x.has_value();
  if (result.half_model) {
    result.footing_x_min = section.x_min();
    result.footing_x_max = section.x_min() + 0.5 * width;
  } else {
    result.footing_x_min = *settings.centre_x - 0.5 * width;
    result.footing_x_max = *settings.centre_x + 0.5 * width;
  }
  if (result.footing_x_min < section.x_min() - tolerance || result.footing_x_max > section.x_max() + tolerance)
    throw core::footing_error(study_case, study_case.footing->source_line, result.half_model ? "width" : "centre_x",
                        "the footing [" + format(result.footing_x_min) + ", " + format(result.footing_x_max) +
                            "] m does not lie on the section [" + format(section.x_min()) + ", " +
                            format(section.x_max()) + "] m (expected it inside geometry.surface)");
  // The footing edges must be mesh nodes, or the loaded width is not B:
  // the ground's vertices always are.
  for (const double edge : {result.footing_x_min, result.footing_x_max})
    if (!is_surface_vertex(section, edge, tolerance))
      throw core::footing_error(study_case, study_case.footing->source_line, result.half_model ? "width" : "centre_x",
                          "the footing edge x = " + format(edge) +
                              " m is not a vertex of geometry.surface (expected a surface point there, so that the "
                              "mesh has a node at the edge)");

  // The founding level's soil gives γ D.
  const double x_middle = 0.5 * (result.footing_x_min + result.footing_x_max);
  const core::Point below{x_middle, section.surface_elevation(x_middle) - 1e-6};
  const auto layer = section.layer_at(below);
  const double unit_weight = layer ? section.layer_material(*layer).unit_weight : 0.0;
  result.surcharge = settings.surcharge + unit_weight * settings.depth;

  ElastoplasticSetup setup;
  setup.settings = settings.fem;
  setup.water = &water;
  setup.water_unit_weight = study_case.water.unit_weight;
  setup.body_force_scale = settings.weightless ? 0.0 : 1.0;
  setup.nan_injection = options.nan_injection;
  setup.footing = FootingBoundary{result.footing_x_min, result.footing_x_max, settings.rough, result.surcharge};
  // Refinement: the footing's neighbourhood, then ever closer to the edges
  // (the pressure under a rigid footing is singular there).
  const double y_min = section.surface_elevation(result.footing_x_min);
  const double y_max = section.surface_elevation(result.footing_x_max);
  std::vector<core::Point> edges{{result.footing_x_max, y_max}};
  if (!result.half_model) edges.push_back({result.footing_x_min, y_min});
  for (int level = 1; level <= settings.refinement_levels; ++level) {
    if (level == 1) {
      setup.refinements.push_back({{result.footing_x_min, y_min}, {result.footing_x_max, y_max}, width});
      continue;
    }
    for (const core::Point& edge : edges)
      setup.refinements.push_back({edge, edge, width / std::pow(2.0, level - 1)});
  }
  // The refinement passes start again on each mesh: not checkpointed.
  if (options.resume && settings.fem.adaptive_refinements > 0)
    throw core::footing_error(study_case, settings.source_line, "fem.adaptive_refinements",
                              "a footing with refinement passes over the mechanism is not checkpointed (expected "
                              "adaptive_refinements = 0 to resume, or no --resume)");
  FootingOptions without_checkpoints = options;
  without_checkpoints.checkpoint_file.clear();
  without_checkpoints.resume = false;
  ElastoplasticSolver solver(section, setup);
  result.n_mpi_ranks = solver.n_ranks();
  const auto run_pass = [&](int pass, std::size_t cells_split) {
    const auto pass_start = Clock::now();
    result.n_cells = solver.n_cells();
    result.n_dofs = solver.n_dofs();
    if (options.progress)
      std::cout << "  FE strip footing" << (pass > 0 ? ", refinement pass " + std::to_string(pass) : std::string())
                << ": B = " << width << " m" << (result.half_model ? " (half model)" : "") << ", "
                << (settings.rough ? "rough" : "smooth") << ", " << result.n_cells << " cells, " << result.n_dofs
                << " DOFs, " << settings.fem.model << ", degree " << settings.fem.degree << "\n";
    const int iterations_before = result.newton_iterations;
    push_footing(solver, study_case, settings.fem.adaptive_refinements == 0 ? options : without_checkpoints, pass,
                 result);
    FootingMeshPass record;
    record.n_cells = result.n_cells;
    record.n_dofs = result.n_dofs;
    record.cells_split = cells_split;
    record.bearing_capacity = result.bearing_capacity;
    record.reached_final_settlement = result.reached_final_settlement;
    record.newton_iterations = result.newton_iterations - iterations_before;
    record.elapsed_s = std::chrono::duration<double>(Clock::now() - pass_start).count();
    result.mesh_passes.push_back(record);
    if (options.progress && settings.fem.adaptive_refinements > 0)
      std::cout << "  pass " << pass << ": q_u = " << std::setprecision(5) << result.bearing_capacity.q_u / 1e3
                << " kPa (" << result.bearing_capacity.criterion << " at s = " << result.bearing_capacity.settlement
                << " m)\n" << std::defaultfloat;
  };
  repeat_on_refined_meshes(settings.fem, result.warnings, run_pass,
                           [&](double fraction) { return solver.refine_where_plastic(fraction); });
  if (options.vtu_path) solver.write_vtu(*options.vtu_path, false);
  result.lu_factorisations = solver.linear_solver_statistics().factorisations;
  result.linear_solver = solver.linear_solver_statistics().method;
  result.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace slopelab::fem
