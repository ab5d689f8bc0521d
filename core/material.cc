#include "core/material.h"

namespace slopelab::core {

MissingMaterialData::MissingMaterialData(const std::string& material,
                                         const std::string& key,
                                         const std::string& analysis)
    : std::runtime_error("material '" + material + "' has no " + key +
                         " (needed by " + analysis + ")"),
      material_(material),
      key_(key) {}

namespace {
double required(const std::optional<double>& value, const Material& material,
                const char* key, const std::string& analysis) {
  if (!value) throw MissingMaterialData(material.name, key, analysis);
  return *value;
}
}  // namespace

Strength Material::strength(const std::string& analysis) const {
  return {required(cohesion, *this, "cohesion", analysis),
          required(friction_angle, *this, "friction_angle", analysis),
          dilatancy_angle};
}

Stiffness Material::stiffness(const std::string& analysis) const {
  return {required(youngs_modulus, *this, "youngs_modulus", analysis),
          required(poisson_ratio, *this, "poisson_ratio", analysis)};
}

Hydraulic Material::hydraulic(const std::string& analysis) const {
  const double k = required(hydraulic_conductivity, *this,
                            "hydraulic_conductivity", analysis);
  if (van_genuchten) return {k, *van_genuchten};
  if (gardner) return {k, *gardner};
  if (haverkamp) return {k, *haverkamp};
  throw MissingMaterialData(name, "soil-water model (van_genuchten, gardner or haverkamp)", analysis);
}

const char* Material::soil_water_key() const {
  if (van_genuchten) return "van_genuchten";
  if (gardner) return "gardner";
  if (haverkamp) return "haverkamp";
  return nullptr;
}

}  // namespace slopelab::core
