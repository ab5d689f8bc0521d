#include "sph/analyses/slope_model.h"

#include <algorithm>
#include <cmath>

#include "sph/numerics/particle_generation.h"
#include "core/required_tables.h"

namespace slopelab::sph {

namespace {

std::vector<std::unique_ptr<ConstitutiveModel>> make_models(const core::Case& study_case,
                                                            const std::string& model, bool per_material,
                                                            double strength_factor, double stiffness_scale) {
  std::vector<std::unique_ptr<ConstitutiveModel>> models;
  ModelOptions options;
  options.strength_factor = strength_factor;
  if (study_case.sph) options.stress_integration = stress_integration_named(study_case.sph->stress_update);
  for (core::Material material : study_case.section.materials()) {
    if (material.youngs_modulus) *material.youngs_modulus *= stiffness_scale;
    const std::string name = per_material ? material.sph_model.value_or(model) : model;
    try {
      models.push_back(make_constitutive_model(name, material, options));
    } catch (const core::MissingMaterialData& missing) {
      throw core::CaseError({study_case.path + ":" + std::to_string(std::max(1, material.source_line)) +
                             ":1: materials." + missing.key() + ": missing for material '" + material.name +
                             "', which the SPH model " + name +
                             " needs (expected a value in its [[materials]] table)"});
    }
  }
  return models;
}

}  // namespace

std::vector<std::unique_ptr<ConstitutiveModel>> make_section_models(const core::Case& study_case,
                                                                    const std::string& default_model,
                                                                    double strength_factor, double stiffness_scale) {
  return make_models(study_case, default_model, true, strength_factor, stiffness_scale);
}

std::vector<std::unique_ptr<ConstitutiveModel>> make_uniform_models(const core::Case& study_case,
                                                                    const std::string& model,
                                                                    double strength_factor, double stiffness_scale) {
  return make_models(study_case, model, false, strength_factor, stiffness_scale);
}

std::vector<std::unique_ptr<ConstitutiveModel>> make_loading_models(const core::Case& study_case,
                                                                    double strength_factor, double stiffness_scale) {
  return study_case.sph->loading_elastic
             ? make_uniform_models(study_case, "linear-elastic", strength_factor, stiffness_scale)
             : make_section_models(study_case, study_case.sph->model, strength_factor, stiffness_scale);
}

double section_sound_speed(const core::Section& section, double stiffness_scale) {
  double sound_speed = 0.0;
  for (const core::Material& material : section.materials()) {
    if (!material.youngs_modulus) continue;
    sound_speed = std::max(sound_speed, std::sqrt(stiffness_scale * *material.youngs_modulus /
                                                  (material.unit_weight / unit_weight_gravity)));
  }
  return sound_speed;
}

SlopeModel build_slope_model(const core::Case& study_case) {
  const core::SphSettings& config = core::required_sph(study_case, "the SPH analysis");
  const core::Section& section = study_case.section;
  SlopeModel model;
  model.soil = section_particles(section, config.dx, lattice_from_name(config.lattice));
  if (model.soil.size() == 0)
    throw core::CaseError({study_case.path + ":" + std::to_string(config.source_line) +
                           ":1: sph.dx: no particle fits the section at this spacing (expected dx "
                           "well below the soil's thickness)"});
  const double h = config.smoothing_ratio * config.dx;
  const int boundary_layers = static_cast<int>(std::ceil(2.0 * h / config.dx - 1e-9));
  const double margin = boundary_layers * config.dx;
  model.boundary = base_boundary_particles<2>(Vector<2>(section.x_min() - margin, 0.0),
                                              Vector<2>(section.x_max() + margin, 0.0), section.base(),
                                              config.dx, boundary_layers, model.soil.density[0]);
  SolverSettings<2>& settings = model.settings;
  settings.dx = config.dx;
  settings.smoothing_length = h;
  settings.kernel = kernel_from_name(config.kernel);
  settings.cfl = config.cfl;
  settings.sound_speed = config.sound_speed.value_or(section_sound_speed(section));
  if (settings.sound_speed <= 0.0)
    throw core::CaseError({study_case.path + ":" + std::to_string(config.source_line) +
                           ":1: sph.sound_speed: no material has youngs_modulus (expected "
                           "sound_speed or the materials' stiffness)"});
  settings.max_speed = config.max_speed.value_or(settings.sound_speed);
  settings.viscosity_alpha = config.viscosity_alpha;
  settings.viscosity_beta = config.viscosity_beta;
  settings.stress_epsilon = config.stress_epsilon;
  settings.stress_exponent = config.stress_exponent;
  settings.gravity = config.gravity;
  settings.base = section.base();
  if (std::count(config.walls.begin(), config.walls.end(), "left") > 0)
    settings.walls.push_back(RollerWall{0, section.x_min(), -1});
  if (std::count(config.walls.begin(), config.walls.end(), "right") > 0)
    settings.walls.push_back(RollerWall{0, section.x_max(), +1});
  if (config.periodic) {
    // The two ends must meet: one ground elevation, a whole number of dx.
    const auto& vertices = section.surface().vertices();
    const double length = section.x_max() - section.x_min();
    const double columns = length / config.dx;
    std::string problem;
    if (std::abs(vertices.front().y - vertices.back().y) > 1e-9 * (1.0 + std::abs(vertices.front().y)))
      problem = "the section's ends are at different ground elevations";
    else if (std::abs(columns - std::round(columns)) > 1e-6)
      problem = "the section's length " + std::to_string(length) + " m is not a whole number of dx";
    if (!problem.empty())
      throw core::CaseError({study_case.path + ":" + std::to_string(config.source_line) + ":1: sph.periodic: " +
                             problem + " (expected periodic ends that match: same elevation, length a multiple of dx)"});
    settings.periodic = PeriodicSides{true, section.x_min(), section.x_max()};
  }
  double top = section.base();
  for (const core::Point& p : section.surface().vertices()) top = std::max(top, p.y);
  settings.domain_lower = Vector<2>(section.x_min(), section.base());
  settings.domain_upper = Vector<2>(section.x_max(), section.base() + 4.0 * (top - section.base()));
  return model;
}

SlopeFace find_slope_face(const core::Section& section) {
  const auto& vertices = section.surface().vertices();
  const double tolerance = 1e-6 * (1.0 + std::abs(section.base()));
  const bool faces_left = section.faces_left();
  // Low end: the right end for a slope facing right.
  SlopeFace face;
  auto walk_in = [&](bool from_right) {
    if (from_right) {
      std::size_t k = vertices.size() - 1;
      while (k > 0 && std::abs(vertices[k - 1].y - vertices.back().y) <= tolerance) --k;
      return vertices[k];
    }
    std::size_t k = 0;
    while (k + 1 < vertices.size() && std::abs(vertices[k + 1].y - vertices.front().y) <= tolerance) ++k;
    return vertices[k];
  };
  face.toe = walk_in(!faces_left);
  face.crest = walk_in(faces_left);
  double lowest = vertices.front().y, highest = vertices.front().y;
  for (const core::Point& p : vertices) {
    lowest = std::min(lowest, p.y);
    highest = std::max(highest, p.y);
  }
  face.height = highest - lowest;
  return face;
}

}  // namespace slopelab::sph
