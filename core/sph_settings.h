#pragma once
// [sph] of the case file (the SPH solver), in SI. Declared in core/case_sph.cc
// (keys, units, defaults, ranges, help) and read there; every default is the
// declared one.
#include <optional>
#include <string>
#include <vector>

#include "core/case_schema.h"
#include "core/units.h"

namespace slopelab::core {

struct SphSettings {
  int source_line = 0;  // line of the [sph] table, for messages

  double dx = 0.0;                 // m, initial particle spacing
  double smoothing_ratio = declared_number("sph.smoothing_ratio");    // h / dx (Bui et al. 2008)
  std::string kernel = declared_text("sph.kernel");   // or "wendland-c2"
  std::string lattice = declared_text("sph.lattice");        // or "hexagonal"
  std::string model = declared_text("sph.model");  // constitutive model of every material
  std::string stress_update = declared_text("sph.stress_update");  // Drucker–Prager: "return-mapping" or "explicit"
  double end_time = declared_number("sph.end_time");          // s, longest simulated runout time
  double cfl = declared_number("sph.cfl");                // dt = cfl h / c
  std::optional<double> sound_speed;  // m/s; none: c = max √(E/ρ)
  std::optional<double> max_speed;    // m/s; none: the sound speed
  double viscosity_alpha = declared_number("sph.artificial_viscosity.alpha");    // α_Π (Bui et al. 2008; Kyoto slope paper eq. 3)
  double viscosity_beta = declared_number("sph.artificial_viscosity.beta");     // β_Π, Monaghan's quadratic term
  double stress_epsilon = declared_number("sph.artificial_stress.epsilon");     // ε (Bui et al. 2008; Kyoto slope paper eq. 7)
  double stress_exponent = declared_number("sph.artificial_stress.n");   // n (Bui et al. 2008; Kyoto slope paper eq. 6)
  double gravity = declared_number("sph.gravity");  // m/s2
  // Gravity loading (initial stress) before the runout.
  double loading_damping = declared_number("sph.gravity_loading.damping");             // local damping coefficient
  double loading_kinetic_energy_tolerance = declared_number("sph.gravity_loading.kinetic_energy_tolerance");  // E_k / peak E_k for "at rest"
  double loading_max_time = declared_number("sph.gravity_loading.max_time");            // s
  bool loading_elastic = declared_flag("sph.gravity_loading.elastic");              // hold the soil elastic meanwhile
  // Initial stress: "gravity-loading" (the phase above) or "k0" (σ_v from
  // the overburden above each particle, σ_h = σ_zz = K0 σ_v; then, with
  // k0_settle, a damped settle with the loading's settings).
  std::string initial_stress = declared_text("sph.initial_stress");
  std::optional<double> k0;  // none: per material, Jáky 1 − sin φ' (ν/(1 − ν) without φ')
  bool k0_settle = declared_flag("sph.k0_settle");
  double kinetic_energy_tolerance = declared_number("sph.kinetic_energy_tolerance");   // runout at rest: E_k / peak E_k
  double output_interval = declared_number("sph.output_interval");             // s between snapshots
  double checkpoint_interval = declared_number("sph.checkpoint_interval");         // s of runout between checkpoints (0: none)
  double strength_factor = declared_number("sph.strength_factor");             // F: c / F, atan(tan φ / F)
  std::vector<std::string> walls = declared_list("sph.walls");  // free-roller walls
  bool periodic = declared_flag("sph.periodic");  // left and right ends joined
};

}  // namespace slopelab::core
