#include "sph/models/drucker_prager.h"

#include <algorithm>
#include <cmath>

#include "core/strength_reduction.h"

namespace slopelab::sph {

DruckerPrager::DruckerPrager(const DruckerPragerParameters& p)
    : integration_(p.integration),
      shear_modulus_(p.youngs_modulus / (2.0 * (1.0 + p.poisson_ratio))),
      bulk_modulus_(p.youngs_modulus / (3.0 * (1.0 - 2.0 * p.poisson_ratio))) {
  // The plane-strain match to Mohr–Coulomb (Bui et al. 2008;
  // core/strength_reduction.h), for the yield surface and, with ψ for φ,
  // for the plastic potential (drucker_prager.h says why).
  const core::DruckerPragerMatch match =
      core::plane_strain_drucker_prager({p.cohesion, p.friction_angle, p.dilatancy_angle});
  alpha_phi_ = match.alpha_phi;
  k_c_ = match.k_c;
  alpha_psi_ = match.alpha_psi;
}

double DruckerPrager::yield_function(const Tensor& stress) const {
  return sqrt_j2(stress) + alpha_phi_ * first_invariant(stress) - k_c_;
}

StressUpdate DruckerPrager::update(const Tensor& stress, const Tensor& strain_rate, const Tensor& spin_rate,
                                   double dt) const {
  return integration_ == StressIntegration::return_mapping
             ? update_by_return_mapping(stress, strain_rate, spin_rate, dt)
             : update_explicitly(stress, strain_rate, spin_rate, dt);
}

// Backward Euler on the yield surface (Simo & Hughes 1998, ch. 3; de Souza
// Neto et al. 2008, sec. 8.3.1 for the Drucker–Prager cone): the objective
// (Jaumann) elastic trial stress, then a plastic correction along the
// potential's gradient at the end of the step, Δσ = −Δλ (G s/√J2 + 3K α_ψ δ),
// with Δλ such that f = 0 afterwards. The trial deviator keeps its
// direction, so for ψ = 0 the return is the stress scaling of Bui et al.
// (2008) applied to the trial stress; where the deviator would change sign
// the stress is beyond the cone's apex and goes to the apex. Exact for
// radial paths and unconditionally stable; at a point first order like the
// forward Euler, but the flow of a whole body does not move with the step
// (docs/sph.md).
StressUpdate DruckerPrager::update_by_return_mapping(const Tensor& stress, const Tensor& strain_rate,
                                                     const Tensor& spin_rate, double dt) const {
  StressUpdate result;
  const double G = shear_modulus_, K = bulk_modulus_;
  const Tensor trial =
      stress + dt * (jaumann_rotation_rate(stress, spin_rate) + elastic_stress_rate(strain_rate, G, K));
  const double trial_root_j2 = sqrt_j2(trial);
  const double trial_i1 = first_invariant(trial);
  const double trial_yield = trial_root_j2 + alpha_phi_ * trial_i1 - k_c_;
  if (!(trial_yield > 0.0)) {
    result.stress = trial;
    return result;
  }
  result.plastic_flow = true;
  const Tensor trial_s = deviator(trial);
  // f(σ_trial − Δσ) = f_trial − Δλ (G + 9 K α_φ α_ψ) = 0.
  const double multiplier = trial_yield / (G + 9.0 * K * alpha_phi_ * alpha_psi_);
  const double root_j2 = trial_root_j2 - G * multiplier;
  if (root_j2 >= 0.0 && trial_root_j2 > 0.0) {
    const double i1 = trial_i1 - 9.0 * K * alpha_psi_ * multiplier;
    result.stress = root_j2 / trial_root_j2 * trial_s + i1 / 3.0 * Tensor::Identity();
    result.plastic_multiplier = dt > 0.0 ? multiplier / dt : 0.0;
    // Δe_p = Δλ s / (2√J2), so √(2/3 Δe_p:Δe_p) = Δλ / √3.
    result.plastic_shear_strain_increment = multiplier / std::sqrt(3.0);
    result.stress_scaling = true;
    return result;
  }
  // Beyond the apex (tension): the apex, I1 = k_c / α_φ, no deviator; the
  // removed deviator is plastic, Δe_p = s / (2G).
  const Tensor removed = trial_s / (2.0 * G);
  result.plastic_shear_strain_increment = std::sqrt(2.0 / 3.0 * (removed.array() * removed.array()).sum());
  result.stress = k_c_ / alpha_phi_ / 3.0 * Tensor::Identity();
  result.tension_cracking = true;
  return result;
}

// Bui et al. (2008): the rate equation by forward Euler from σ_n, then the
// tension cracking and stress scaling (drucker_prager.h).
StressUpdate DruckerPrager::update_explicitly(const Tensor& stress, const Tensor& strain_rate,
                                              const Tensor& spin_rate, double dt) const {
  StressUpdate result;
  const double G = shear_modulus_, K = bulk_modulus_;
  Tensor rate = jaumann_rotation_rate(stress, spin_rate) + elastic_stress_rate(strain_rate, G, K);

  // Plastic flow from a stress on the yield surface (Kyoto slope paper
  // eq. 15-16 with 3 sin ψ replaced by α_ψ: drucker_prager.h).
  // "On the surface" allows for round-off: the corrections below leave the
  // stress exactly on it up to a relative 1e-9.
  const Tensor s = deviator(stress);
  const double root_j2 = sqrt_j2(stress);
  const double strength = -alpha_phi_ * first_invariant(stress) + k_c_;
  const double tolerance = 1e-9 * std::max({std::abs(strength), root_j2, 1.0});
  if (root_j2 > 0.0 && root_j2 - strength >= -tolerance) {
    const double numerator = 3.0 * alpha_phi_ * K * strain_rate.trace() +
                             G / root_j2 * (s.array() * strain_rate.array()).sum();
    const double lambda_rate = numerator / (9.0 * alpha_phi_ * alpha_psi_ * K + G);
    if (lambda_rate > 0.0) {
      rate -= lambda_rate * (3.0 * K * alpha_psi_ * Tensor::Identity() + G / root_j2 * s);
      result.plastic_flow = true;
      result.plastic_multiplier = lambda_rate;
      // ė_p = λ̇ s / (2√J2) (deviatoric part of λ̇ ∂g/∂σ), so
      // √(2/3 ė_p:ė_p) = λ̇ / √3.
      result.plastic_shear_strain_increment += lambda_rate * dt / std::sqrt(3.0);
    }
  }
  Tensor updated = stress + dt * rate;

  // Tension cracking (Bui et al. 2008): beyond the apex move the
  // stress along the hydrostatic axis back to I1 = k_c / α_φ. With φ = 0
  // (no apex) this correction does not apply.
  if (alpha_phi_ > 0.0) {
    const double i1 = first_invariant(updated);
    if (-alpha_phi_ * i1 + k_c_ < 0.0) {
      updated -= (i1 - k_c_ / alpha_phi_) / 3.0 * Tensor::Identity();
      result.tension_cracking = true;
    }
  }
  // Stress scaling (Bui et al. 2008): deviator back onto the surface.
  const double updated_root_j2 = sqrt_j2(updated);
  const double updated_strength = std::max(0.0, -alpha_phi_ * first_invariant(updated) + k_c_);
  if (updated_root_j2 > updated_strength) {
    const double ratio = updated_strength / updated_root_j2;
    const Tensor updated_s = deviator(updated);
    // The removed deviator is plastic: Δe_p = (1 − r) s / (2G).
    const Tensor removed = (1.0 - ratio) * updated_s / (2.0 * G);
    result.plastic_shear_strain_increment +=
        std::sqrt(2.0 / 3.0 * (removed.array() * removed.array()).sum());
    updated = ratio * updated_s + first_invariant(updated) / 3.0 * Tensor::Identity();
    result.stress_scaling = true;
  }
  result.stress = updated;
  return result;
}

std::unique_ptr<ConstitutiveModel> create_drucker_prager(const core::Material& material,
                                                         const ModelOptions& options) {
  const double strength_factor = options.strength_factor;
  const core::Stiffness stiffness = material.stiffness("sph");
  const core::Strength strength = material.strength("sph");
  DruckerPragerParameters p;
  p.youngs_modulus = stiffness.youngs_modulus;
  p.poisson_ratio = stiffness.poisson_ratio;
  // Strength reduction: c / F, atan(tan φ / F), ψ ≤ φ_F.
  const core::StrengthParameters reduced = core::reduced_strength(
      {strength.cohesion, strength.friction_angle, strength.dilatancy_angle}, strength_factor);
  p.cohesion = reduced.cohesion;
  p.friction_angle = reduced.friction_angle;
  p.dilatancy_angle = reduced.dilatancy_angle;
  p.integration = options.stress_integration;
  return std::make_unique<DruckerPrager>(p);
}

}  // namespace slopelab::sph
