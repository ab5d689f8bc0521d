#pragma once
// The interface every soil constitutive model of the SPH solver implements,
// and the pieces they share (stress invariants, the Jaumann rotation rate).
//
// Stresses and rates are full 3×3 tensors in every dimension: in 2D plane
// strain the z row and column of the strain and spin rates are zero while
// σ_zz still evolves (K ε̇_kk − 2G ε̇_kk / 3), so one model serves 2D and 3D
// without a dimension switch. Tension is positive (the project's convention).
#include <Eigen/Core>

#include <cmath>

#include <memory>
#include <string>

#include "core/material.h"

namespace slopelab::sph {

using Tensor = Eigen::Matrix3d;

// What one stress update did (history state lives with the particle; the
// model itself is stateless, so one instance serves all particles of a
// material and the update can run in parallel).
struct StressUpdate {
  Tensor stress = Tensor::Zero();
  // Increment of the accumulated equivalent plastic shear strain
  // ∫ √(2/3 ė_p : ė_p) dt, ė_p the deviatoric plastic strain rate.
  double plastic_shear_strain_increment = 0.0;
  double plastic_multiplier = 0.0;  // λ̇ applied (0 when none)
  bool plastic_flow = false;        // λ̇ > 0 on the yield surface
  bool tension_cracking = false;    // moved to the apex (I1 → k_c / α_φ)
  bool stress_scaling = false;      // deviator scaled back to the surface
};

class ConstitutiveModel {
 public:
  virtual ~ConstitutiveModel() = default;
  virtual std::string name() const = 0;
  virtual double shear_modulus() const = 0;  // G, Pa
  virtual double bulk_modulus() const = 0;   // K, Pa
  // σ at t + dt from σ at t under the strain rate ε̇ and spin rate ω̇
  // (Bui et al. 2008; Univ. Indonesia slope paper eq. 27-28): from the
  // objective elastic trial stress, with the model's return to its yield
  // surface (the Drucker–Prager model also offers Bui et al.'s forward
  // Euler, StressIntegration).
  virtual StressUpdate update(const Tensor& stress, const Tensor& strain_rate,
                              const Tensor& spin_rate, double dt) const = 0;
};

// I1 = σ_kk.
inline double first_invariant(const Tensor& stress) { return stress.trace(); }
// s = σ − I1/3 δ.
inline Tensor deviator(const Tensor& stress) {
  return stress - stress.trace() / 3.0 * Tensor::Identity();
}
// √J2, J2 = s:s / 2.
inline double sqrt_j2(const Tensor& stress) {
  const Tensor s = deviator(stress);
  return std::sqrt(0.5 * (s.array() * s.array()).sum());
}

// The rotation part of the Jaumann stress rate (Bui et al. 2008; Kyoto slope
// paper eq. 15): σ^{αγ} ω̇^{βγ} + σ^{γβ} ω̇^{αγ} = (σ ω̇ᵀ + ω̇ σ)^{αβ}
// = (ω̇ σ − σ ω̇)^{αβ} since ω̇ is antisymmetric. (The GEOMATE seismic paper,
// eq. 3, misprints the indices as σ^{αβ} ω̇^{βγ} + σ^{βγ} ω̇^{αγ}; the Univ.
// Indonesia slope paper, eq. 29, prints ω̇^{γα} in the second term, which
// flips its sign. A test rotates a
// pre-stressed body rigidly and checks that the invariants stay.)
inline Tensor jaumann_rotation_rate(const Tensor& stress, const Tensor& spin_rate) {
  return spin_rate * stress - stress * spin_rate;
}

// Hooke's law in rate form (Bui et al. 2008; Univ. Indonesia slope paper
// eq. 29):
// σ̇ = 2G ė + K ε̇_kk δ with ė = ε̇ − ε̇_kk/3 δ the deviatoric strain rate.
// (The Kyoto slope paper, eq. 15, and the GEOMATE seismic paper, eq. 1 and
// 3, print 2G ε̇ in place of 2G ė, which would make the bulk modulus
// K + 2G/3; Bui et al. 2008 use ė.)
inline Tensor elastic_stress_rate(const Tensor& strain_rate, double shear_modulus,
                                  double bulk_modulus) {
  const double volumetric = strain_rate.trace();
  return 2.0 * shear_modulus * (strain_rate - volumetric / 3.0 * Tensor::Identity()) +
         bulk_modulus * volumetric * Tensor::Identity();
}

// The equivalent shear rate of Jop, Forterre & Pouliquen (2006),
// |γ̇| = √(½ γ̇_ij γ̇_ij) with γ̇_ij = 2 ė_ij, i.e. √(2 ė:ė) for the
// deviatoric strain rate ė: γ̇ itself in simple shear (ε̇_xy = γ̇/2). (The
// Univ. Indonesia slope paper, eq. 15 and 18, prints √(ε̇:ε̇), which is γ̇/√2 in simple shear and makes
// the shear stress √2 μ P.)
inline double equivalent_shear_rate(const Tensor& strain_rate) {
  const Tensor rate_deviator = deviator(strain_rate);
  return std::sqrt(2.0 * (rate_deviator.array() * rate_deviator.array()).sum());
}

// The return of the rate-dependent (viscoplastic) models: where the trial
// stress in `update.stress` has √J2 above `strength` (≥ 0), its deviator is
// scaled back to √J2 = strength, keeping its direction and the mean stress
// (as the Drucker–Prager stress scaling); the removed deviator counts as
// plastic, Δe_p = (1 − r) s/(2G), and sets plastic_flow / stress_scaling.
inline void return_deviator_to(double strength, double shear_modulus, StressUpdate& update) {
  const double root_j2 = sqrt_j2(update.stress);
  if (!(root_j2 > strength)) return;
  const double ratio = strength / root_j2;
  const Tensor s = deviator(update.stress);
  const Tensor removed = (1.0 - ratio) * s / (2.0 * shear_modulus);
  update.plastic_shear_strain_increment +=
      std::sqrt(2.0 / 3.0 * (removed.array() * removed.array()).sum());
  update.stress = ratio * s + update.stress.trace() / 3.0 * Tensor::Identity();
  update.plastic_flow = true;
  update.stress_scaling = true;
}

// How an elasto-plastic model advances its stress over a step
// (sph.stress_update; sph/models/drucker_prager.h): a return mapping of the
// elastic trial stress, or forward Euler of the rate equation as Bui et al.
// (2008).
enum class StressIntegration { return_mapping, explicit_rate };

// "return-mapping" or "explicit"; throws std::invalid_argument otherwise.
StressIntegration stress_integration_named(const std::string& name);

// What every model is created with beside its material.
struct ModelOptions {
  double strength_factor = 1.0;  // F: c / F, atan(tan φ / F)
  StressIntegration stress_integration = StressIntegration::return_mapping;
};

// The model called `name` for `material` with strength reduced by
// options.strength_factor; models are registered in one string-keyed table
// (sph/models/constitutive_model.cc). Throws std::invalid_argument for an
// unknown name and core::MissingMaterialData when the material lacks a
// group the model needs.
std::unique_ptr<ConstitutiveModel> make_constitutive_model(const std::string& name,
                                                           const core::Material& material,
                                                           const ModelOptions& options);

}  // namespace slopelab::sph
