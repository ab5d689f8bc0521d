// [srm] (with [srm.fem] for the FE and [srm.sph] for the SPH strength reduction) and [footing]: key declarations and readers. Each key is
// declared once with its unit, default, range and help (the reader takes
// defaults and ranges from here; docs/case-file.md is generated from it).

#include "core/units.h"
#include "core/case_sections.h"
#include "core/schema_builders.h"

namespace slopelab::core {

namespace {

using namespace schema;


// [srm.fem] and [footing.fem] share their keys: the mesh, the model and the
// Newton solver of the FE elasto-plastic analysis.
std::vector<KeySpec> fem_solver_keys(const std::string& table, const std::string& analysis) {
  return {
      key(table, K::table, "Finite-element settings of the " + analysis + " (slopelab " + analysis + " --solver fem)."),
      unit(fallback(above(key(table + ".mesh_size", K::number, "Target edge length of the triangles (each split into three quadrilaterals)."), 0.0), 1.0), "m"),
      fallback(range(key(table + ".degree", K::integer, "Polynomial degree of the FE_Q displacement elements (1 linear, 2 quadratic, 3 cubic; with integration = bbar, 2 and 3 are free of volumetric locking under isochoric plastic flow; under dilatant flow the cubic cell locks less, docs/fem-srm.md)."), 1.0, true, 3.0, true), 2),
      choices(fallback_text(key(table + ".model", K::string, "Constitutive model: Mohr-Coulomb (principal-space return with edge and apex returns) or Drucker-Prager matched to Mohr-Coulomb in plane strain (the SPH constants of Bui et al. 2008); both non-associated with the materials' dilatancy_angle."), "\"mohr-coulomb\""),
              {"mohr-coulomb", "drucker-prager"}),
      fallback(range(key(table + ".load_steps", K::integer, "Initial number of equal load increments."), 1.0, true, 1000.0, true), 4),
      fallback(range(key(table + ".max_cutbacks", K::integer, "How often a failed increment may be halved; failing at the smallest increment is non-convergence."), 0.0, true, 20.0, true), 5),
      fallback(range(key(table + ".newton_tolerance", K::number, "Newton convergence: norm of the out-of-balance force over the norm of the external (or internal) force. Points near the yield surface switching between elastic and plastic make the residual only piecewise smooth, so much tighter values stall; PLAXIS uses 1e-2 (tolerated error)."), 0.0, false, 1e-2, true), 1e-3),
      fallback(range(key(table + ".max_iterations", K::integer, "Iterations (Newton or elastic-stiffness) per increment before it counts as not converged."), 2.0, true, 1000.0, true), 30),
      choices(fallback_text(key(table + ".iteration", K::string, "Nonlinear iteration of each increment: newton (consistent tangent, line search on the incremental potential; fastest where it converges), elastic-stiffness (the initial-stiffness method with the elastic matrix factorised once, as PLAXIS's iterative procedure, Anderson-accelerated: slower, but its step is always defined), or newton-then-elastic (Newton until a step fails to reduce the out-of-balance force, then elastic-stiffness for the rest of the increment: for non-associated flow on nearly cohesionless soil, where the tangent is indefinite and apex points leave nodes without stiffness)."), "\"newton\""),
              {"newton", "elastic-stiffness", "newton-then-elastic"}),
      choices(fallback_text(key(table + ".integration", K::string, "Gauss quadrature of the cells: full ((p+1) x (p+1) points), reduced (p x p, as Griffiths & Lane 1999 with 8-node quadrilaterals: fewer incompressibility constraints, but spurious zero-energy modes), or bbar (full, with the volumetric strain projected onto polynomials of degree p - 1 per cell, B-bar: no volumetric locking under isochoric plastic flow (psi = 0) and no spurious modes; under dilatant flow the flow rule ties the volume change to the shear at every point and the cell still locks)."), "\"full\""),
              {"full", "reduced", "bbar"}),
      choices(fallback_text(key(table + ".element", K::string, "Shape functions of degree 2: lagrange (the 9-node quadrilateral, FE_Q(2)) or serendipity (the 8-node quadrilateral of Griffiths & Lane 1999: FE_Q(2) with the centre node tied to the edge and corner nodes). With integration = reduced (2 x 2 points) the 8-node cell's one spurious mode does not propagate from cell to cell, unlike the 9-node cell's, and its 4 plastic constraints on about 6 free DoFs per cell do not lock under dilatant flow (psi > 0), which B-bar does not relax (docs/fem-srm.md). serendipity needs degree = 2."), "\"lagrange\""),
              {"lagrange", "serendipity"}),
      choices(fallback_text(key(table + ".parallel", K::string, "Which FE solver runs: auto (the distributed one under mpirun -np N with N > 1, else the serial one), serial (one process: the whole mesh, UMFPACK; under mpirun every rank would repeat the run, so auto is the choice there), or distributed (p4est mesh, Trilinos matrix and vectors, MUMPS direct solver; also on one rank, the same computation as on N ranks up to round-off)."), "\"auto\""),
              {"auto", "serial", "distributed"}),
      fallback(range(key(table + ".adaptive_refinements", K::integer, "Passes of refinement over the mechanism (as OptumG2's adaptive meshing): after the " + analysis + " has run, the cells with the most plastic strain in the last increment (the collapse mechanism: integral over the cell of the increment of equivalent plastic strain, or of the accumulated one when the last increment was elastic; only cells that yielded) are split into four and the whole " + analysis + " is repeated from zero stress on the refined mesh. The result is the last pass; every pass is reported (cells, DOFs, result): a mesh study along the shear bands."), 0.0, true, 6.0, true), 0),
      fallback(range(key(table + ".adaptive_fraction", K::number, "Fraction of the cells split in each adaptive_refinements pass, those with the largest indicator (fewer if fewer yielded); each pass multiplies the cells by up to 1 + 3 x adaptive_fraction."), 0.0, false, 1.0, true), 0.25),
  };
}

FemSolverSettings read_fem_solver(const TableReader& parent) {
  FemSolverSettings settings;
  const auto table = parent.table("fem");
  if (!table) return settings;
  settings.mesh_size = table->number("mesh_size").value_or(settings.mesh_size);
  settings.degree = static_cast<int>(table->integer("degree").value_or(settings.degree));
  settings.model = table->string("model").value_or(settings.model);
  settings.load_steps = static_cast<int>(table->integer("load_steps").value_or(settings.load_steps));
  settings.max_cutbacks = static_cast<int>(table->integer("max_cutbacks").value_or(settings.max_cutbacks));
  settings.newton_tolerance = table->number("newton_tolerance").value_or(settings.newton_tolerance);
  settings.max_iterations = static_cast<int>(table->integer("max_iterations").value_or(settings.max_iterations));
  settings.iteration = table->string("iteration").value_or(settings.iteration);
  settings.integration = table->string("integration").value_or(settings.integration);
  settings.element = table->string("element").value_or(settings.element);
  if (settings.element == "serendipity" && settings.degree != 2)
    table->error("element", "serendipity is the 8-node quadrilateral and needs degree = 2 (degree is " +
                                std::to_string(settings.degree) + ")");
  settings.parallel = table->string("parallel").value_or(settings.parallel);
  settings.adaptive_refinements =
      static_cast<int>(table->integer("adaptive_refinements").value_or(settings.adaptive_refinements));
  settings.adaptive_fraction = table->number("adaptive_fraction").value_or(settings.adaptive_fraction);
  return settings;
}

}  // namespace

std::vector<KeySpec> srm_schema_keys() {
  std::vector<KeySpec> keys{
      key("srm", K::table, "Strength reduction (slopelab srm): c / F and atan(tan(phi) / F) for every material, F bracketed then bisected; a trial fails when the solver cannot find equilibrium."),
      fallback(range(key("srm.fos_tolerance", K::number, "Bisection stops when the bracket [stable F, failing F] is narrower than this."), 1e-4, true, 0.5, true), 0.01),
      fallback_text(key("srm.bracket", K::number_pair, "First two trial factors [F_low, F_high], 0 < F_low < F_high; each end is moved (F_low / 1.5, F_high * 1.5) until F_low is stable and F_high fails. When absent, slopelab srm, compare and study start from [FOS / 1.2, 1.2 FOS] around the LEM FOS of the same section and water ([lem], Bishop or its first method), from which the FE and SPH FOS rarely differ by 20 %; without [lem], or when the LEM finds no slip surface, [1.0, 2.0]."), "[1.0, 2.0]"),
      fallback(range(key("srm.max_trials", K::integer, "Most trial factors evaluated (bracketing and bisection together); more is an error."), 2.0, true, 200.0, true), 40),
  };
  for (auto&& spec : fem_solver_keys("srm.fem", "strength reduction")) keys.push_back(spec);
  const std::vector<KeySpec> sph_keys{
      key("srm.sph", K::table, "SPH strength reduction (slopelab srm --solver sph; particles and numerics from [sph]): gravity equilibration once, then each trial F restarts from it with c / F, atan(tan(phi) / F) and is classified converged or failed from the displacement-time curve d(t) of monitored points (crest, quarter points of the face, toe): rate = (d(t) - d(t - window)) / window."),
      unit(fallback(at_least(key("srm.sph.settling_time", K::number, "Trial time before the rest rule applies (the elastic response to the reduced strength); the displacement rule applies from the start."), 0.0), 2.0), "s"),
      unit(fallback(above(key("srm.sph.window", K::number, "Window over which the displacement rate of the monitored points is measured; samples are taken every window / 4."), 0.0), 0.25), "s"),
      unit(fallback(above(key("srm.sph.rate_tolerance", K::number, "Converged when the displacement rate is below rate_tolerance x slope height and not above the previous window's rate (at confirmations consecutive samples). A rate above it, even a growing one, is not a failure by itself: a stable slope can redistribute its stress by accelerating plastic flow for seconds before it stops; failure is the displacement threshold, or a rate still not decreasing at max_time."), 0.0), 2e-3), "1/s"),
      fallback(range(key("srm.sph.failure_displacement", K::number, "Failed as soon as the largest monitored displacement exceeds failure_displacement x slope height."), 0.0, false, 1.0, true), 0.05),
      fallback(range(key("srm.sph.confirmations", K::integer, "Consecutive samples for which the rest rule must hold before the trial is classified converged."), 1.0, true, 100.0, true), 4),
      unit(fallback(above(key("srm.sph.max_time", K::number, "Longest trial; a trial still undecided then is failed when its displacement rate is not decreasing, else converged (reported as decided at max_time)."), 0.0), 8.0), "s"),
      fallback(range(key("srm.sph.damping", K::number, "Local damping coefficient during the trials (as sph.gravity_loading.damping): quasi-static trials; it changes how fast a stable slope comes to rest, not whether a failing one accelerates. 0: undamped (artificial viscosity only)."), 0.0, true, 1.0, false), 0.5),
      unit(fallback(at_least(key("srm.sph.ramp_time", K::number, "Time over which the strength factor rises linearly from 1 to the trial's F (0: at once). Reducing the strength at once releases the stress above the reduced yield surface in one step, and the inertia of that release can carry a slope past equilibrium that a slow reduction would keep."), 0.0), 1.0), "s"),
      fallback(range(key("srm.sph.parallel_trials", K::integer, "Trials run at the same time in one process (one thread each); 1 runs one trial at a time with the [sph] OpenMP threads inside it. Under mpirun -np N every rank runs this many: W = N x parallel_trials trials per round, the first round both bracket ends (and W - 2 points between them), then W points dividing the bracket [largest converged, smallest failed] equally (fewer when fewer reach fos_tolerance; W = 1: bisection)."), 1.0, true, 2.0, true), 1),
      unit(fallback_text(at_least(key("srm.sph.water_time", K::number, "Time at which a time-dependent pore-pressure field ([water] rising_table, seepage) is evaluated; the trials see it frozen there."), 0.0), "lem.time when there is a [lem] table, else 0"), "s"),
      fallback(range(key("srm.sph.band_fraction", K::number, "Slip line: vertical strips whose peak accumulated plastic shear strain is below band_fraction x the field's maximum lie outside the shear band."), 0.0, false, 1.0, false), 0.3),
  };
  keys.insert(keys.end(), sph_keys.begin(), sph_keys.end());
  const std::vector<KeySpec> footing_keys{
      key("footing", K::table, "Rigid strip footing pushed into the ground by prescribed settlement (slopelab footing): load-settlement curve and bearing capacity q_u."),
      required(unit(above(key("footing.width", K::number, "Footing width B."), 0.0), "m")),
      unit(fallback(at_least(key("footing.depth", K::number, "Embedment depth D; the soil above the founding level is replaced by the surcharge gamma D beside the footing (the footing sits on the ground surface of the section)."), 0.0), 0.0), "m"),
      choices(fallback_text(key("footing.interface", K::string, "Soil-footing interface: rough (no horizontal slip) or smooth (free horizontal slip)."), "\"rough\""),
              {"rough", "smooth"}),
      unit(fallback_text(key("footing.centre_x", K::number, "x of the footing's centre; at the left side of the section the model is the symmetric half (rollers on that side)."), "geometry x_min (symmetric half model)"), "m"),
      unit(fallback(at_least(key("footing.surcharge", K::number, "Vertical pressure on the ground beside the footing (added to gamma D)."), 0.0), 0.0), "kPa"),
      required(unit(above(key("footing.settlement", K::number, "Final prescribed settlement of the footing."), 0.0), "m")),
      fallback(range(key("footing.steps", K::integer, "Settlement increments (each may be cut back on non-convergence)."), 1.0, true, 10000.0, true), 50),
      choices(fallback_text(key("footing.criterion", K::string, "How q_u is read from the load-settlement curve: peak-or-plateau (the peak, or the plateau where the pressure grows by less than 1 % over the last 10 % of the settlement, else the pressure at settlement_ratio B), or settlement-ratio (the pressure at settlement_ratio B)."), "\"peak-or-plateau\""),
              {"peak-or-plateau", "settlement-ratio"}),
      fallback(range(key("footing.settlement_ratio", K::number, "Relative settlement s / B at which q_u is read when there is no peak or plateau (or always, criterion = settlement-ratio)."), 0.0, false, 1.0, true), 0.1),
      fallback(key("footing.weightless", K::boolean, "Ignore the soil's weight in the footing analysis (for the weightless factors N_c and N_q); the surcharge gamma D of an embedded footing still uses the unit weight."), 0.0, "false"),
      fallback(range(key("footing.refinement_levels", K::integer, "Local refinements of the mesh around the footing: the first splits every cell within B of the footing into four, each further one (k = 2, 3, ...) the cells within B / 2^(k-1) of its edges, where the pressure is singular."), 0.0, true, 6.0, true), 2),
  };
  keys.insert(keys.end(), footing_keys.begin(), footing_keys.end());
  for (auto&& spec : fem_solver_keys("footing.fem", "footing")) keys.push_back(spec);
  const std::vector<KeySpec> sph_footing_keys{
      key("footing.sph", K::table, "SPH footing penetration (slopelab footing --solver sph; particles and numerics from [sph], initial stress by sph.initial_stress): the footing is a block of rigid particles on the ground, held still while the soil comes to rest under its weight, then pushed down at a constant speed (as in the METU footing paper); its pressure is the soil's reaction on its particles over the footing width in the model."),
      unit(fallback(range(key("footing.sph.speed", K::number, "Penetration speed of the footing (the METU footing paper: 1 cm/s). The response is quasi-static when the speed is far below the sound speed and the inertia of the soil it drags is small against the footing load; docs/fem-srm.md (SPH strip footing) shows q_u at 1 and 2 cm/s."), 0.0, false, 10.0, true), 0.01), "m/s"),
      fallback(range(key("footing.sph.damping", K::number, "Local damping coefficient while the footing is pushed (the METU footing paper reduces the out-of-balance force by 20 %: 0.2); 0: artificial viscosity only."), 0.0, true, 1.0, false), 0.2),
      fallback(range(key("footing.sph.thickness", K::integer, "Thickness of the footing in particle rows of spacing dx; at least 2h / dx rows (3 at h = 1.2 dx) so that the soil under it sees a full kernel support of footing particles."), 1.0, true, 50.0, true), 3),
      unit(fallback_text(above(key("footing.sph.dx", K::number, "Particle spacing of the footing run, overriding sph.dx (a resolution study on one case file)."), 0.0), "sph.dx"), "m"),
      fallback(range(key("footing.sph.stiffness_scale", K::number, "Young's modulus of every material is multiplied by this in the SPH footing run (the sound speed c = sqrt(E / rho) and with it the time step dt = C h / c follow). The limit pressure of an elastic-perfectly plastic soil does not depend on E, but the settlement at which it is reached grows as 1 / scale while dt grows only as 1 / sqrt(scale): reaching q_u takes sqrt(1 / scale) times more steps. For checking that q_u does not depend on E, not for speed."), 1e-6, true, 1.0, true), 1.0),
      unit(fallback(at_least(key("footing.sph.ramp_settlement", K::number, "Settlement over which the footing's speed rises linearly from 0 to speed (0: the full speed at once, which sends a stress wave from the footing)."), 0.0), 0.0), "m"),
  };
  keys.insert(keys.end(), sph_footing_keys.begin(), sph_footing_keys.end());
  return keys;
}

std::optional<SrmSettings> read_srm(const TableReader& top) {
  const auto table = top.table("srm");
  if (!table) return std::nullopt;
  SrmSettings srm;
  srm.source_line = table->line();
  srm.fos_tolerance = table->number("fos_tolerance").value_or(srm.fos_tolerance);
  if (table->has("bracket")) {
    if (auto bracket = table->number_pair("bracket")) {
      if (!(bracket->first > 0.0))
        table->error("bracket", "F_low = " + format_number(bracket->first) +
                                    " is not a strength factor (expected 0 < F_low < F_high)");
      else
        srm.bracket = *bracket, srm.bracket_given = true;
    }
  }
  srm.max_trials = static_cast<int>(table->integer("max_trials").value_or(srm.max_trials));
  srm.fem = read_fem_solver(*table);
  if (const auto sph = table->table("sph")) {
    SphSrmSettings& settings = srm.sph;
    settings.settling_time = sph->number("settling_time").value_or(settings.settling_time);
    settings.window = sph->number("window").value_or(settings.window);
    settings.rate_tolerance = sph->number("rate_tolerance").value_or(settings.rate_tolerance);
    settings.failure_displacement = sph->number("failure_displacement").value_or(settings.failure_displacement);
    settings.confirmations = static_cast<int>(sph->integer("confirmations").value_or(settings.confirmations));
    settings.max_time = sph->number("max_time").value_or(settings.max_time);
    settings.damping = sph->number("damping").value_or(settings.damping);
    settings.ramp_time = sph->number("ramp_time").value_or(settings.ramp_time);
    settings.parallel_trials = static_cast<int>(sph->integer("parallel_trials").value_or(settings.parallel_trials));
    if (sph->has("water_time")) settings.water_time = sph->number("water_time");
    settings.band_fraction = sph->number("band_fraction").value_or(settings.band_fraction);
    if (settings.ramp_time > settings.settling_time)
      sph->error("ramp_time", "ramp_time = " + format_number(settings.ramp_time) + " s ends after settling_time = " +
                                  format_number(settings.settling_time) + " s (expected ramp_time <= settling_time)");
    if (sph->has("max_time") && sph->has("settling_time") && settings.max_time <= settings.settling_time)
      sph->error("max_time", "max_time = " + format_number(settings.max_time) + " s is not after settling_time = " +
                                 format_number(settings.settling_time) + " s (expected max_time > settling_time)");
  }
  return srm;
}

std::optional<FootingSettings> read_footing(const TableReader& top) {
  const auto table = top.table("footing");
  if (!table) return std::nullopt;
  FootingSettings footing;
  footing.source_line = table->line();
  footing.width = table->number("width").value_or(0.0);
  footing.depth = table->number("depth").value_or(footing.depth);
  if (auto interface = table->string("interface")) footing.rough = *interface == "rough";
  if (table->has("centre_x")) footing.centre_x = table->number("centre_x");
  if (auto surcharge = table->number("surcharge")) footing.surcharge = *surcharge * kilo;
  footing.settlement = table->number("settlement").value_or(0.0);
  footing.steps = static_cast<int>(table->integer("steps").value_or(footing.steps));
  footing.criterion = table->string("criterion").value_or(footing.criterion);
  footing.settlement_ratio = table->number("settlement_ratio").value_or(footing.settlement_ratio);
  if (table->has("settlement_ratio") && table->has("settlement") && footing.width > 0.0 &&
      footing.settlement < footing.settlement_ratio * footing.width)
    table->error("settlement", "settlement = " + format_number(footing.settlement) +
                                   " m stops before settlement_ratio * width = " +
                                   format_number(footing.settlement_ratio * footing.width) +
                                   " m (expected settlement >= settlement_ratio * width)");
  footing.weightless = table->boolean("weightless").value_or(footing.weightless);
  footing.refinement_levels =
      static_cast<int>(table->integer("refinement_levels").value_or(footing.refinement_levels));
  footing.fem = read_fem_solver(*table);
  if (const auto sph = table->table("sph")) {
    SphFootingSettings& settings = footing.sph;
    settings.source_line = sph->line();
    settings.speed = sph->number("speed").value_or(settings.speed);
    settings.damping = sph->number("damping").value_or(settings.damping);
    settings.thickness = static_cast<int>(sph->integer("thickness").value_or(settings.thickness));
    if (sph->has("thickness")) settings.thickness_line = static_cast<int>(sph->region("thickness").begin.line);
    if (sph->has("dx")) settings.dx = sph->number("dx");
    settings.stiffness_scale = sph->number("stiffness_scale").value_or(settings.stiffness_scale);
    settings.ramp_settlement = sph->number("ramp_settlement").value_or(settings.ramp_settlement);
    if (sph->has("ramp_settlement") && table->has("settlement") && settings.ramp_settlement >= footing.settlement)
      sph->error("ramp_settlement", "ramp_settlement = " + format_number(settings.ramp_settlement) +
                                        " m is not below settlement = " + format_number(footing.settlement) +
                                        " m (expected ramp_settlement < settlement)");
  }
  return footing;
}

}  // namespace slopelab::core
