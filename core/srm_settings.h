#pragma once
// [srm] (strength reduction, FE and SPH) and [footing] (bearing capacity,
// FE and SPH) of the case file, in SI. Declared (keys, units, defaults,
// ranges, help) and read in core/case_srm.cc; every default is the declared
// one. [srm.fem] and [footing.fem] share their declarations.
#include <optional>
#include <string>
#include <utility>

#include "core/case_schema.h"
#include "core/units.h"

namespace slopelab::core {

// The FE part of [srm] and [footing] ([srm.fem], [footing.fem]): mesh,
// constitutive model and nonlinear solver.
struct FemSolverSettings {
  double mesh_size = declared_number("srm.fem.mesh_size");                // m, target triangle edge length
  int degree = declared_integer("srm.fem.degree");                        // FE_Q degree (2: no volumetric locking)
  std::string model = declared_text("srm.fem.model");    // or "drucker-prager"
  int load_steps = declared_integer("srm.fem.load_steps");                    // initial load increments
  int max_cutbacks = declared_integer("srm.fem.max_cutbacks");                  // halvings of a failed increment
  double newton_tolerance = declared_number("srm.fem.newton_tolerance");        // ‖R‖ / ‖F‖ (PLAXIS: 1e-2)
  int max_iterations = declared_integer("srm.fem.max_iterations");               // iterations per increment
  // "newton", "elastic-stiffness" or "newton-then-elastic" (fem/mechanics/elastoplastic_path.cc)
  std::string iteration = declared_text("srm.fem.iteration");
  std::string integration = declared_text("srm.fem.integration");      // Gauss (p+1)^2, or "reduced": p^2
  // "lagrange" (FE_Q(p)) or "serendipity" (p = 2: the 8-node quadrilateral,
  // FE_Q(2) with the centre node tied to the others; fem/mechanics/serendipity_constraints.h)
  std::string element = declared_text("srm.fem.element");
  // "auto": the distributed solver (p4est, Trilinos, MUMPS) under mpirun
  // with more than one rank, else the serial one (UMFPACK); "serial" or
  // "distributed" to choose (distributed on one rank: the same path as on N).
  std::string parallel = declared_text("srm.fem.parallel");
  // Refinement over the mechanism: after the analysis, the cells with the
  // most plastic strain in the last increment (adaptive_fraction of them)
  // are split and the analysis repeated, adaptive_refinements times
  // (fem/mechanics/elastoplastic_solver.h, refine_where_plastic).
  int adaptive_refinements = declared_integer("srm.fem.adaptive_refinements");
  double adaptive_fraction = declared_number("srm.fem.adaptive_fraction");
};

// The SPH part of [srm] ([srm.sph]): how a strength-reduction
// trial is run and classified (sph/analyses/trial_classifier.h, sph/analyses/strength_reduction.h).
struct SphSrmSettings {
  double settling_time = declared_number("srm.sph.settling_time");          // s before the rest rule applies
  double window = declared_number("srm.sph.window");                // s, the displacement rate is measured over this
  double rate_tolerance = declared_number("srm.sph.rate_tolerance");        // 1/s: rate / slope height below this is rest
  double failure_displacement = declared_number("srm.sph.failure_displacement");  // displacement / slope height above this is failure
  int confirmations = declared_integer("srm.sph.confirmations");               // consecutive samples the rest rule must hold
  double max_time = declared_number("srm.sph.max_time");               // s, longest trial
  double damping = declared_number("srm.sph.damping");                // local damping during the trials
  double ramp_time = declared_number("srm.sph.ramp_time");              // s over which F rises linearly from 1 to the trial's F
  int parallel_trials = declared_integer("srm.sph.parallel_trials");             // trials run at once (1 or 2)
  std::optional<double> water_time;    // s; none: [lem] time, else 0
  double band_fraction = declared_number("srm.sph.band_fraction");          // slip line: strips below this × peak strain are outside
};

struct SrmSettings {
  int source_line = 0;  // line of the [srm] table, for messages

  double fos_tolerance = declared_number("srm.fos_tolerance");                       // bisect until the bracket is this narrow
  std::pair<double, double> bracket = declared_pair("srm.bracket");       // first trial factors (stable, failing)
  bool bracket_given = false;  // srm.bracket in the case (else the caller may start from the LEM FOS)
  std::string bracket_source = "srm.bracket";  // where `bracket` came from, for the summary
  int max_trials = declared_integer("srm.max_trials");                               // trial factors in all
  FemSolverSettings fem;
  SphSrmSettings sph;
};

// The SPH part of [footing] ([footing.sph]): how the rigid footing
// particles are pushed (sph/analyses/strip_footing.h); particles and numerics from [sph].
struct SphFootingSettings {
  int source_line = 0;                 // line of [footing.sph] (0: absent)
  int thickness_line = 0;              // line of footing.sph.thickness (0: absent)
  double speed = declared_number("footing.sph.speed");                 // m/s, penetration speed (METU footing paper: 1 cm/s)
  double damping = declared_number("footing.sph.damping");                // local damping while pushing (METU footing paper: 20 %)
  int thickness = declared_integer("footing.sph.thickness");                   // footing thickness in particle rows (dx)
  std::optional<double> dx;            // m; none: sph.dx
  double stiffness_scale = declared_number("footing.sph.stiffness_scale");        // E of every material × this in the SPH run
  double ramp_settlement = declared_number("footing.sph.ramp_settlement");        // m over which the speed rises from 0
};

struct FootingSettings {
  int source_line = 0;  // line of the [footing] table, for messages

  double width = 0.0;                  // m, B
  double depth = declared_number("footing.depth");                  // m, D (embedment: the soil above is a surcharge γ D)
  bool rough = declared_text("footing.interface") == "rough";                   // rough: no horizontal slip under the footing
  std::optional<double> centre_x;      // m; none: the left side (symmetric half model)
  double surcharge = declared_number("footing.surcharge") * kilo;              // Pa, on the ground beside the footing
  double settlement = 0.0;             // m, prescribed final settlement
  int steps = declared_integer("footing.steps");                      // settlement increments
  std::string criterion = declared_text("footing.criterion");  // or "settlement-ratio"
  double settlement_ratio = declared_number("footing.settlement_ratio");       // q_u at s = ratio · B (fallback or criterion)
  bool weightless = declared_flag("footing.weightless");             // soil weight ignored (N_c, N_q); γ D still uses it
  int refinement_levels = declared_integer("footing.refinement_levels");           // local mesh refinements around the footing
  FemSolverSettings fem;
  SphFootingSettings sph;
};

}  // namespace slopelab::core
