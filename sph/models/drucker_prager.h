#pragma once
// Drucker–Prager elastic–perfectly plastic soil after Bui et al. (2008),
// with non-associated flow (as the METU footing, Kyoto slope and GEOMATE
// seismic papers restate it; docs/references.md):
//   yield     f = √J2 + α_φ I1 − k_c                (Kyoto slope paper eq. 12)
//   constants α_φ = tan φ / √(9 + 12 tan² φ),
//             k_c = 3c / √(9 + 12 tan² φ)  (plane-strain match to
//             Mohr–Coulomb, Kyoto slope paper eq. 13)
//   potential g = √J2 + α_ψ I1,  α_ψ = tan ψ / √(9 + 12 tan² ψ)
//   rate      σ̇ = ω̇σ − σω̇ + 2G ė + K ε̇_kk δ
//                 − λ̇ (3 K α_ψ δ + G/√J2 s)          (Kyoto slope paper eq. 15)
//   λ̇ = (3 α_φ K ε̇_kk + G/√J2 s:ε̇) / (9 α_φ α_ψ K + G)     (its eq. 16)
// Those papers (the METU footing paper, the Kyoto slope paper eq. 14-16, the
// GEOMATE seismic paper eq. 1-4) print the potential
// g = √J2 + 3 I1 sin ψ, hence 9 K sin ψ and 27 α_φ K sin ψ. That is not
// associated at ψ = φ (3 sin φ is 9.4 α_φ at 31°), and in plane strain it
// admits no steady plastic flow beyond ψ ≈ 11°: ε̇_zz = 0 with ε̇_zz^p =
// λ̇ (3 sin ψ + s_zz / (2√J2)) needs |s_zz| = 6 sin ψ √J2, while |s_zz| ≤
// (2/√3) √J2. A loose sand with ψ = φ = 31° threw its surface particles out
// at 50-100 m/s within 0.5 s. α_ψ from ψ as α_φ from φ (eq. 13) is the
// plane-strain match of the potential: ψ = φ is associated, ψ = 0 isochoric
// (unchanged), and it is the potential of the FE's Drucker–Prager
// (fem/mechanics/drucker_prager_plane_strain.cc), so both solve the same model.
// The Kyoto slope paper's eq. 15 prints 2G ε̇ for the deviatoric 2G ė (see
// sph/models/constitutive_model.h).
//
// Two integrations of the rate equation over a step (sph.stress_update):
// - return mapping (the default): the elastic trial stress σ_n + dt (ω̇σ − σω̇
//   + 2G ė + K ε̇_kk δ), returned onto the surface along ∂g/∂σ at the end of
//   the step (backward Euler; drucker_prager.cc). Its result at dt and at
//   2 dt agree: the column collapse's deposit is the same at cfl 0.2 and 0.4
//   (docs/performance.md), so the step is limited by stability alone.
// - explicit, as Bui et al. (2008): forward Euler of the rate equation, λ̇
//   applied only when the stress is on the yield surface and λ̇ > 0. The
//   explicit update drifts off the surface, so two corrections follow:
//   tension cracking — where −α_φ I1 + k_c < 0 the stress is moved to the
//   apex along the hydrostatic axis (I1 → k_c / α_φ); stress scaling — where
//   √J2 > −α_φ I1 + k_c the deviator is scaled by r = (−α_φ I1 + k_c) / √J2.
//   First-order in dt: the deposit drops by 0.8 % per 0.1 of cfl.
#include "sph/models/constitutive_model.h"

namespace slopelab::sph {

struct DruckerPragerParameters {
  double youngs_modulus = 0.0;   // Pa
  double poisson_ratio = 0.0;
  double cohesion = 0.0;         // Pa
  double friction_angle = 0.0;   // rad
  double dilatancy_angle = 0.0;  // rad
  StressIntegration integration = StressIntegration::return_mapping;
};

class DruckerPrager final : public ConstitutiveModel {
 public:
  explicit DruckerPrager(const DruckerPragerParameters& parameters);
  std::string name() const override { return "drucker-prager"; }
  double shear_modulus() const override { return shear_modulus_; }
  double bulk_modulus() const override { return bulk_modulus_; }
  double alpha_phi() const { return alpha_phi_; }
  double k_c() const { return k_c_; }
  // f(σ); > 0 outside the elastic domain.
  double yield_function(const Tensor& stress) const;
  StressUpdate update(const Tensor& stress, const Tensor& strain_rate, const Tensor& spin_rate,
                      double dt) const override;

 private:
  StressUpdate update_by_return_mapping(const Tensor& stress, const Tensor& strain_rate, const Tensor& spin_rate,
                                        double dt) const;
  StressUpdate update_explicitly(const Tensor& stress, const Tensor& strain_rate, const Tensor& spin_rate,
                                 double dt) const;

  StressIntegration integration_;
  double shear_modulus_;
  double bulk_modulus_;
  double alpha_phi_;
  double k_c_;
  double alpha_psi_;
};

// Reads E, ν, c, φ, ψ of `material`; c / F and atan(tan φ / F), with ψ
// limited to the reduced φ (Griffiths & Lane 1999; Kyoto slope paper eq. 20).
std::unique_ptr<ConstitutiveModel> create_drucker_prager(const core::Material& material,
                                                         const ModelOptions& options);

}  // namespace slopelab::sph
