#include "sph/models/constitutive_model.h"

#include <functional>
#include <map>
#include <stdexcept>

#include "sph/models/bingham.h"
#include "sph/models/drucker_prager.h"
#include "sph/models/linear_elastic.h"
#include "sph/models/mu_i_rheology.h"

namespace slopelab::sph {

namespace {

using Creator = std::function<std::unique_ptr<ConstitutiveModel>(const core::Material&, const ModelOptions&)>;

// The models without a choice of stress integration take the strength factor alone.
template <auto create>
std::unique_ptr<ConstitutiveModel> with_strength_factor(const core::Material& material, const ModelOptions& options) {
  return create(material, options.strength_factor);
}

// Every constitutive model, by the name the case file uses (sph.model,
// materials.sph_model).
const std::map<std::string, Creator>& model_table() {
  static const std::map<std::string, Creator> table{
      {"bingham", with_strength_factor<create_bingham>},
      {"drucker-prager", create_drucker_prager},
      {"linear-elastic", with_strength_factor<create_linear_elastic>},
      {"mu-i", with_strength_factor<create_mu_i_rheology>},
  };
  return table;
}

}  // namespace

std::unique_ptr<ConstitutiveModel> make_constitutive_model(const std::string& name,
                                                           const core::Material& material,
                                                           const ModelOptions& options) {
  const auto found = model_table().find(name);
  if (found == model_table().end())
    throw std::invalid_argument("unknown SPH constitutive model \"" + name + "\"");
  return found->second(material, options);
}

StressIntegration stress_integration_named(const std::string& name) {
  if (name == "return-mapping") return StressIntegration::return_mapping;
  if (name == "explicit") return StressIntegration::explicit_rate;
  throw std::invalid_argument("unknown stress update \"" + name + "\" (expected return-mapping or explicit)");
}

}  // namespace slopelab::sph
