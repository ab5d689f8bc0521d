// [sph]: key declarations and reader (the SPH solver, sph/). Each key is declared once
// with its unit, default, range and help (the reader takes defaults and
// ranges from here; docs/case-file.md is generated from it).
#include "core/case_sections.h"
#include "core/schema_builders.h"

namespace slopelab::core {

using namespace schema;  // key(), required(), unit(), fallback(), ... (core/schema_builders.h)

std::vector<KeySpec> sph_schema_keys() {
  return {
      key("sph", K::table, "SPH elasto-plastic soil analysis after Bui et al. (2008) (slopelab runout)."),
      required(unit(above(key("sph.dx", K::number, "Initial particle spacing; the section is filled with particles at this spacing."), 0.0), "m")),
      fallback(range(key("sph.smoothing_ratio", K::number, "Smoothing length over spacing, h / dx (kernel support 2h)."), 1.0, true, 2.0, true), 1.2),
      choices(fallback_text(key("sph.kernel", K::string, "Smoothing kernel."), "\"cubic-spline\""), {"cubic-spline", "wendland-c2"}),
      choices(fallback_text(key("sph.lattice", K::string, "Initial particle arrangement: square, or hexagonal (rows offset by dx/2, spaced dx sqrt(3)/2)."), "\"square\""), {"square", "hexagonal"}),
      choices(fallback_text(key("sph.model", K::string, "Constitutive model of the soil: Drucker-Prager elastic-perfectly plastic (plane-strain match to Mohr-Coulomb, non-associated with dilatancy_angle), linear elastic, or the viscous alternatives for fluidised runout mu-i and bingham (parameters per material). A material's own sph_model overrides it."), "\"drucker-prager\""), {"drucker-prager", "linear-elastic", "mu-i", "bingham"}),
      choices(fallback_text(key("sph.stress_update", K::string, "How the Drucker-Prager stress is advanced over a time step: return-mapping (an elastic trial stress returned onto the yield surface along the plastic potential, backward Euler: the deposit does not depend on the step) or explicit (the rate equation of Bui et al. 2008 by forward Euler, then their tension cracking and stress scaling: first-order in the step, as the source paper)."), "\"return-mapping\""), {"return-mapping", "explicit"}),
      unit(fallback(above(key("sph.end_time", K::number, "Longest simulated runout time; the run ends earlier once the soil is at rest (kinetic_energy_tolerance)."), 0.0), 10.0), "s"),
      fallback(range(key("sph.cfl", K::number, "Courant factor C of the time step dt = C h / c. With the return-mapping stress update the deposit of a granular collapse is the same at 0.05 and at 0.4 (docs/sph.md); the explicit update needs about 0.05 for it."), 0.0, false, 0.5, true), 0.4),
      unit(fallback_text(above(key("sph.sound_speed", K::number, "Numerical sound speed c for the time step and the artificial viscosity."), 0.0), "max sqrt(E/rho) over the materials"), "m/s"),
      unit(fallback_text(above(key("sph.max_speed", K::number, "A particle faster than this stops the run as a numerical failure."), 0.0), "the sound speed"), "m/s"),
      key("sph.artificial_viscosity", K::table, "Monaghan artificial viscosity (Monaghan & Gingold 1983, as Bui et al. 2008), acting only between approaching particles: { alpha, beta }."),
      fallback(range(key("sph.artificial_viscosity.alpha", K::number, "Linear coefficient alpha_Pi."), 0.0, true, 10.0, true), 0.1),
      fallback(range(key("sph.artificial_viscosity.beta", K::number, "Quadratic coefficient beta_Pi."), 0.0, true, 10.0, true), 0.0),
      key("sph.artificial_stress", K::table, "Artificial stress against the tensile instability (Gray et al. 2001, as Bui et al. 2008), on tensile principal stresses only: { epsilon, n }."),
      fallback(range(key("sph.artificial_stress.epsilon", K::number, "Coefficient epsilon (0 switches it off)."), 0.0, true, 1.0, true), 0.5),
      fallback(range(key("sph.artificial_stress.n", K::number, "Exponent n of (W_ij / W(dx))^n."), 1.0, true, 10.0, true), 2.55),
      unit(fallback(range(key("sph.gravity", K::number, "Gravitational acceleration, acting in -y."), 0.0, true, 100.0, true), standard_gravity), "m/s2"),
      key("sph.gravity_loading", K::table, "Initial stresses by gravity loading with local damping until the soil is at rest, before the runout: { damping, kinetic_energy_tolerance, max_time, elastic }."),
      fallback(range(key("sph.gravity_loading.damping", K::number, "Local damping coefficient (Cundall 1987): each acceleration component is reduced by damping |a| in the direction of the velocity."), 0.0, true, 1.0, false), 0.7),
      fallback(range(key("sph.gravity_loading.kinetic_energy_tolerance", K::number, "At rest when the kinetic energy falls below this fraction of its peak in the loading phase."), 0.0, false, 1.0, false), 1e-4),
      unit(fallback(above(key("sph.gravity_loading.max_time", K::number, "Longest simulated loading time; not at rest by then is an error."), 0.0), 2.0), "s"),
      fallback(key("sph.gravity_loading.elastic", K::boolean, "Hold the soil linear elastic during gravity loading (then the initial stress is the elastic one)."), 1.0, "true"),
      choices(fallback_text(key("sph.initial_stress", K::string, "How the initial stresses are set before the runout: gravity-loading (the soil settles under its own weight with local damping, sph.gravity_loading), or k0 (sigma_v = the weight of the soil straight above each particle through the layers, sigma_h = sigma_zz = K0 sigma_v, no shear; then the damped settle of k0_settle)."), "\"gravity-loading\""), {"gravity-loading", "k0"}),
      fallback_text(range(key("sph.k0", K::number, "Earth pressure coefficient at rest K0 = sigma_h / sigma_v of initial_stress = \"k0\", for every material."), 0.0, false, 5.0, true), "per material: Jaky 1 - sin(friction_angle); nu / (1 - nu) without friction_angle"),
      fallback(key("sph.k0_settle", K::boolean, "After the K0 stresses, settle with local damping until at rest (the gravity_loading settings), so that a sloping section picks up the shear stresses K0 leaves out."), 1.0, "true"),
      fallback(range(key("sph.kinetic_energy_tolerance", K::number, "The runout is at rest (and ends) when the kinetic energy, past its peak, falls below this fraction of the peak."), 0.0, false, 1.0, false), 1e-3),
      unit(fallback(above(key("sph.output_interval", K::number, "Simulated time between field snapshots (HDF5 + XDMF) and history rows."), 0.0), 0.1), "s"),
      unit(fallback(range(key("sph.checkpoint_interval", K::number, "Simulated time between checkpoints, rewritten atomically: of the runout (results/<case>/checkpoint.bin) and of the SPH footing's penetration (footing_checkpoint.bin). slopelab runout --resume and slopelab footing --solver sph --resume continue from the last one and reproduce the uninterrupted run. 0: no checkpoints."), 0.0, true, 1e9, true), 0.0), "s"),
      fallback(range(key("sph.strength_factor", K::number, "Strength reduction factor F for the runout: c / F and atan(tan(phi) / F)."), 1.0, true, 100.0, true), 1.0),
      fallback(key("sph.periodic", K::boolean, "Join the section's left and right ends (periodic sides): a particle leaving one end enters the other, and each end sees the other's particles as its neighbours. For an infinitely long layer or slope (a site-response layer on a shaking table) in a section one period long; the two ends must have the same ground elevation, the length must be a whole number of dx, and walls = []."), 0.0, "false"),
      may_be_empty(choices(fallback_text(key("sph.walls", K::string_list, "Section sides closed by free-roller walls (ghost particles, Bui et al. 2008); the base is always a fixed wall. [] leaves both sides open; a particle leaving an open side stops the run."), "[\"left\", \"right\"]"), {"left", "right"})),
  };
}

// The SPH keys of [[materials]]: the constitutive model per material and the
// parameters of the viscous models (sph/models/mu_i_rheology.h, sph/models/bingham.h).
std::vector<KeySpec> sph_material_schema_keys() {
  return {
      choices(fallback_text(key("materials.sph_model", K::string, "SPH constitutive model of this material: drucker-prager, linear-elastic, or for fluidised runout mu-i (granular mu(I) rheology, parameters in mu_i) or bingham (viscoplastic, parameters in bingham); both are elastic below yield (youngs_modulus, poisson_ratio) with the bulk response K."), "sph.model"), {"drucker-prager", "linear-elastic", "mu-i", "bingham"}),
      key("materials.mu_i", K::table, "mu(I) rheology (Jop, Forterre & Pouliquen 2006), mu(I) = mu_s + (mu_2 - mu_s) / (i0 / I + 1), I = gamma_dot d / sqrt(p / rho_s), flow where sqrt(J2) = mu(I) p: an inline table with mu_s, mu_2, i0, grain_diameter, grain_density. Needed by sph_model = \"mu-i\"."),
      required(above(key("materials.mu_i.mu_s", K::number, "Static friction coefficient mu_s (I -> 0); strength reduction divides it by F."), 0.0)),
      required(above(key("materials.mu_i.mu_2", K::number, "Limiting friction coefficient mu_2 (I -> infinity); above mu_s."), 0.0)),
      required(above(key("materials.mu_i.i0", K::number, "Reference inertial number I0."), 0.0)),
      required(unit(above(key("materials.mu_i.grain_diameter", K::number, "Grain diameter d."), 0.0), "m")),
      required(unit(above(key("materials.mu_i.grain_density", K::number, "Density of the grains rho_s (not the bulk density)."), 0.0), "kg/m3")),
      key("materials.bingham", K::table, "Bingham viscoplastic fluid, flow where sqrt(J2) = yield_stress + plastic_viscosity gamma_dot: an inline table with yield_stress, plastic_viscosity. Needed by sph_model = \"bingham\"."),
      required(unit(at_least(key("materials.bingham.yield_stress", K::number, "Yield stress tau_y; strength reduction divides it by F."), 0.0), "kPa")),
      required(unit(at_least(key("materials.bingham.plastic_viscosity", K::number, "Plastic viscosity eta_p."), 0.0), "Pa s")),
  };
}

void read_sph_material(const TableReader& table, Material& material) {
  material.sph_model = table.string("sph_model");
  if (auto mu_i = table.table("mu_i")) {
    MuIRheology parameters;
    parameters.static_friction = mu_i->number("mu_s").value_or(0.0);
    parameters.limiting_friction = mu_i->number("mu_2").value_or(0.0);
    parameters.reference_inertial_number = mu_i->number("i0").value_or(0.0);
    parameters.grain_diameter = mu_i->number("grain_diameter").value_or(0.0);
    parameters.grain_density = mu_i->number("grain_density").value_or(0.0);
    if (mu_i->has("mu_s") && mu_i->has("mu_2") && !(parameters.limiting_friction > parameters.static_friction))
      mu_i->error("mu_2", "mu_2 must exceed mu_s (expected mu_s < mu_2)");
    material.mu_i = parameters;
  }
  if (auto bingham = table.table("bingham")) {
    BinghamParameters parameters;
    parameters.yield_stress = bingham->number("yield_stress").value_or(0.0) * 1000.0;  // kPa → Pa
    parameters.plastic_viscosity = bingham->number("plastic_viscosity").value_or(0.0);
    material.bingham = parameters;
  }
  const std::string model = material.sph_model.value_or("");
  if (model == "mu-i" && !table.has("mu_i"))
    table.error("sph_model", "material '" + material.name +
                                 "' uses the mu-i model without its parameters (expected mu_i = { mu_s, mu_2, "
                                 "i0, grain_diameter, grain_density } in its [[materials]] table)");
  if (model == "bingham" && !table.has("bingham"))
    table.error("sph_model", "material '" + material.name +
                                 "' uses the bingham model without its parameters (expected bingham = { "
                                 "yield_stress, plastic_viscosity } in its [[materials]] table)");
}

std::optional<SphSettings> read_sph(const TableReader& top) {
  const auto table = top.table("sph");
  if (!table) return std::nullopt;
  SphSettings sph;
  sph.source_line = table->line();
  sph.dx = table->number("dx").value_or(0.0);
  sph.smoothing_ratio = table->number("smoothing_ratio").value_or(sph.smoothing_ratio);
  sph.kernel = table->string("kernel").value_or(sph.kernel);
  sph.lattice = table->string("lattice").value_or(sph.lattice);
  sph.model = table->string("model").value_or(sph.model);
  sph.stress_update = table->string("stress_update").value_or(sph.stress_update);
  sph.end_time = table->number("end_time").value_or(sph.end_time);
  sph.cfl = table->number("cfl").value_or(sph.cfl);
  sph.sound_speed = table->number("sound_speed");
  sph.max_speed = table->number("max_speed");
  if (auto viscosity = table->table("artificial_viscosity")) {
    sph.viscosity_alpha = viscosity->number("alpha").value_or(sph.viscosity_alpha);
    sph.viscosity_beta = viscosity->number("beta").value_or(sph.viscosity_beta);
  }
  if (auto stress = table->table("artificial_stress")) {
    sph.stress_epsilon = stress->number("epsilon").value_or(sph.stress_epsilon);
    sph.stress_exponent = stress->number("n").value_or(sph.stress_exponent);
  }
  sph.gravity = table->number("gravity").value_or(sph.gravity);
  if (auto loading = table->table("gravity_loading")) {
    sph.loading_damping = loading->number("damping").value_or(sph.loading_damping);
    sph.loading_kinetic_energy_tolerance =
        loading->number("kinetic_energy_tolerance").value_or(sph.loading_kinetic_energy_tolerance);
    sph.loading_max_time = loading->number("max_time").value_or(sph.loading_max_time);
    sph.loading_elastic = loading->boolean("elastic").value_or(sph.loading_elastic);
  }
  sph.initial_stress = table->string("initial_stress").value_or(sph.initial_stress);
  sph.k0 = table->number("k0");
  sph.k0_settle = table->boolean("k0_settle").value_or(sph.k0_settle);
  if (table->has("k0") && sph.initial_stress != "k0")
    table->error("k0", "k0 is given but initial_stress is \"" + sph.initial_stress +
                           "\" (expected initial_stress = \"k0\" with it)");
  sph.kinetic_energy_tolerance =
      table->number("kinetic_energy_tolerance").value_or(sph.kinetic_energy_tolerance);
  sph.output_interval = table->number("output_interval").value_or(sph.output_interval);
  sph.checkpoint_interval = table->number("checkpoint_interval").value_or(sph.checkpoint_interval);
  sph.strength_factor = table->number("strength_factor").value_or(sph.strength_factor);
  if (auto walls = table->string_list("walls")) sph.walls = *walls;
  sph.periodic = table->boolean("periodic").value_or(sph.periodic);
  if (sph.periodic && !sph.walls.empty())
    table->error("periodic", "periodic sides and free-roller walls on the same sides (expected walls = [] with periodic = true)");
  return sph;
}

}  // namespace slopelab::core
