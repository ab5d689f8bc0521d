// Drucker–Prager and linear elastic stress updates. The explicit update of
// Bui et al. (2008): one test per return zone (elastic, plastic flow with
// λ̇ > 0, tension cracking to the apex, stress scaling), plastic volume
// change with ψ = 0 and ψ > 0. The return mapping: on the surface after the
// step and its plastic volume change. Both: Hooke inside, the apex, and the
// accuracy against the closed-form solution of a shear that turns the
// deviator. The Jaumann rate under rigid rotation. References are
// closed-form.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>

#include "sph/models/drucker_prager.h"
#include "sph/models/linear_elastic.h"

using namespace slopelab::sph;

namespace {

constexpr double degree = M_PI / 180.0;

// The explicit update unless said otherwise: most tests below check its zones.
DruckerPragerParameters soil(double cohesion, double phi_deg, double psi_deg,
                             StressIntegration integration = StressIntegration::explicit_rate) {
  DruckerPragerParameters p;
  p.integration = integration;
  p.youngs_modulus = 10e6;
  p.poisson_ratio = 0.3;
  p.cohesion = cohesion;
  p.friction_angle = phi_deg * degree;
  p.dilatancy_angle = psi_deg * degree;
  return p;
}

Tensor diagonal(double xx, double yy, double zz) {
  Tensor t = Tensor::Zero();
  t(0, 0) = xx;
  t(1, 1) = yy;
  t(2, 2) = zz;
  return t;
}

// A plane-strain simple shear rate ε̇_xy = ε̇_yx = rate.
Tensor shear_rate(double rate) {
  Tensor t = Tensor::Zero();
  t(0, 1) = t(1, 0) = rate;
  return t;
}

// A stress on the yield surface of `model`: mean stress I1 / 3 and a pure
// shear s_xy with √J2 = s_xy = −α_φ I1 + k_c.
Tensor stress_on_surface(const DruckerPrager& model, double i1) {
  Tensor t = diagonal(i1 / 3.0, i1 / 3.0, i1 / 3.0);
  t(0, 1) = t(1, 0) = -model.alpha_phi() * i1 + model.k_c();
  return t;
}

}  // namespace

TEST(DruckerPrager, PlaneStrainConstants) {
  // Bui et al. 2008 (Kyoto slope paper eq. 13) at φ = 30°, c = 10 kPa, by hand.
  const DruckerPrager model(soil(10e3, 30.0, 0.0));
  const double t = std::tan(30.0 * degree);
  EXPECT_NEAR(model.alpha_phi(), t / std::sqrt(9.0 + 12.0 * t * t), 1e-15);
  EXPECT_NEAR(model.alpha_phi(), 0.57735 / std::sqrt(13.0), 1e-6);
  EXPECT_NEAR(model.k_c(), 30e3 / std::sqrt(13.0), 1e-6);
}

TEST(DruckerPrager, ElasticZoneMatchesHooke) {
  // Inside the surface both updates are Hooke's law.
  for (StressIntegration integration : {StressIntegration::explicit_rate, StressIntegration::return_mapping}) {
    const DruckerPrager model(soil(10e3, 30.0, 0.0, integration));
    const Tensor stress = diagonal(-100e3, -100e3, -100e3);
    const Tensor rate = shear_rate(1e-3);
    const double dt = 1e-3;
    const StressUpdate update = model.update(stress, rate, Tensor::Zero(), dt);
    EXPECT_FALSE(update.plastic_flow || update.tension_cracking || update.stress_scaling);
    const double G = 10e6 / 2.6;
    EXPECT_NEAR(update.stress(0, 1), 2.0 * G * 1e-3 * dt, 1e-9);
    EXPECT_NEAR(update.stress(0, 0), -100e3, 1e-9);
    EXPECT_EQ(update.plastic_shear_strain_increment, 0.0);
    // The same as the linear elastic model.
    const LinearElastic elastic(10e6, 0.3);
    EXPECT_TRUE(elastic.update(stress, rate, Tensor::Zero(), dt).stress.isApprox(update.stress, 1e-14));
  }
}

TEST(DruckerPrager, YieldWithPositiveMultiplierStaysOnSurface) {
  const DruckerPrager model(soil(5e3, 30.0, 0.0));
  // A stress on the yield surface: p = −100 kPa mean, deviator chosen so
  // that √J2 = −α I1 + k_c.
  const double i1 = -300e3;
  const Tensor stress = stress_on_surface(model, i1);
  const double root_j2 = stress(0, 1);  // J2 = s_xy² for pure shear
  ASSERT_NEAR(model.yield_function(stress), 0.0, 1e-6);
  const double dt = 1e-4;
  const StressUpdate update = model.update(stress, shear_rate(1e-2), Tensor::Zero(), dt);
  EXPECT_TRUE(update.plastic_flow);
  // λ̇ from the Kyoto slope paper's eq. 16: ε̇_kk = 0, s:ε̇ = 2 s_xy ε̇_xy, denominator G (ψ = 0).
  const double G = model.shear_modulus();
  const double expected_lambda = (G / root_j2) * 2.0 * root_j2 * 1e-2 / G;
  EXPECT_NEAR(update.plastic_multiplier, expected_lambda, 1e-12 * expected_lambda);
  // Continued shearing on the surface: the shear stress does not grow
  // (perfect plasticity) and the stress stays on the surface.
  EXPECT_NEAR(update.stress(0, 1), root_j2, 1e-6 * root_j2);
  EXPECT_NEAR(model.yield_function(update.stress), 0.0, 1e-6 * root_j2);
  EXPECT_NEAR(update.plastic_shear_strain_increment, expected_lambda * dt / std::sqrt(3.0), 1e-15);
}

TEST(DruckerPrager, UnloadingFromSurfaceIsElastic) {
  const DruckerPrager model(soil(5e3, 30.0, 0.0));
  const double i1 = -300e3;
  const Tensor stress = stress_on_surface(model, i1);
  const double root_j2 = stress(0, 1);  // J2 = s_xy² for pure shear
  const StressUpdate update = model.update(stress, shear_rate(-1e-2), Tensor::Zero(), 1e-4);
  EXPECT_FALSE(update.plastic_flow);  // λ̇ < 0: no plastic term
  EXPECT_LT(update.stress(0, 1), root_j2);
}

TEST(DruckerPrager, ZeroDilatancyGivesNoPlasticVolumeChange) {
  // On the surface, shear plus compaction: with ψ = 0 the mean stress
  // changes by exactly K ε̇_kk dt (the plastic term has no isotropic part);
  // with ψ > 0 the plastic term relieves compression (dilatancy).
  for (double psi : {0.0, 10.0}) {
    const DruckerPrager model(soil(5e3, 30.0, psi));
    const double i1 = -300e3;
    const Tensor stress = stress_on_surface(model, i1);
    Tensor rate = shear_rate(1e-2);
    rate(0, 0) = 1e-4;  // a little extension: the stress moves along the surface
    const double dt = 1e-5;
    const StressUpdate update = model.update(stress, rate, Tensor::Zero(), dt);
    ASSERT_TRUE(update.plastic_flow);
    const double elastic_change = 3.0 * model.bulk_modulus() * rate.trace() * dt;
    const double change = update.stress.trace() - stress.trace();
    if (psi == 0.0) {
      EXPECT_NEAR(change, elastic_change, 1e-9 * std::abs(elastic_change));
    } else {
      // Plastic volumetric rate λ̇ · 3 α_ψ (tr ∂g/∂σ, g = √J2 + α_ψ I1):
      // I1 changes by −3 K · 3 α_ψ λ̇ dt.
      const double tan_psi = std::tan(psi * degree);
      const double alpha_psi = tan_psi / std::sqrt(9.0 + 12.0 * tan_psi * tan_psi);
      const double plastic = -9.0 * model.bulk_modulus() * alpha_psi * update.plastic_multiplier * dt;
      EXPECT_NEAR(change, elastic_change + plastic, 1e-6 * std::abs(plastic));
      EXPECT_LT(change, elastic_change);
    }
  }
}

// ψ = φ is associated flow: the plastic part of the stress rate is
// λ̇ D : ∂f/∂σ = λ̇ (3 K α_φ I + G s / √J2), normal to the yield surface in
// the energy metric. (The potential 3 I1 sin ψ that the Kyoto slope, METU
// footing and GEOMATE seismic papers print gives 9 K sin φ for
// the isotropic part, 9.4 times too much at φ = 31°.)
TEST(DruckerPrager, DilatancyEqualToFrictionIsAssociated) {
  const DruckerPrager model(soil(0.1e3, 31.0, 31.0));
  const double i1 = -300e3;
  const Tensor stress = stress_on_surface(model, i1);
  const double root_j2 = stress(0, 1);  // J2 = s_xy² for pure shear
  Tensor rate = shear_rate(1e-2);
  const double dt = 1e-7;
  const StressUpdate update = model.update(stress, rate, Tensor::Zero(), dt);
  ASSERT_TRUE(update.plastic_flow);
  const double K = model.bulk_modulus(), G = model.shear_modulus();
  const Tensor elastic_rate = 2.0 * G * (rate - rate.trace() / 3.0 * Tensor::Identity()) +
                              K * rate.trace() * Tensor::Identity();
  const Tensor plastic_rate = elastic_rate - (update.stress - stress) / dt;
  const Tensor s = stress - stress.trace() / 3.0 * Tensor::Identity();
  const Tensor normal = 3.0 * K * model.alpha_phi() * Tensor::Identity() + G / root_j2 * s;
  const Tensor expected = update.plastic_multiplier * normal;
  EXPECT_NEAR((plastic_rate - expected).norm(), 0.0, 1e-6 * expected.norm());
  // The isotropic part in particular: 3 K α_φ λ̇ per diagonal entry.
  EXPECT_NEAR(plastic_rate.trace() / 3.0, 3.0 * K * model.alpha_phi() * update.plastic_multiplier,
              1e-6 * std::abs(expected.trace()));
}

// Hydrostatic tension beyond the apex plus a small deviator: both updates
// end at the apex. The explicit one gets there by the tension cracking and
// then the stress scaling (at the apex the strength is zero, so the scaling
// removes the deviator); the return mapping in one step.
TEST(DruckerPrager, TensionCrackingMovesToApex) {
  for (StressIntegration integration : {StressIntegration::explicit_rate, StressIntegration::return_mapping}) {
    const DruckerPrager model(soil(5e3, 30.0, 0.0, integration));
    const double apex_i1 = model.k_c() / model.alpha_phi();
    Tensor stress = diagonal(apex_i1, apex_i1, apex_i1);  // I1 = 3 × apex
    stress(0, 1) = stress(1, 0) = 100.0;
    const StressUpdate update = model.update(stress, Tensor::Zero(), Tensor::Zero(), 1e-4);
    EXPECT_TRUE(update.tension_cracking);
    EXPECT_NEAR(update.stress.trace(), apex_i1, 1e-9 * apex_i1);
    if (integration == StressIntegration::explicit_rate) EXPECT_TRUE(update.stress_scaling);
    EXPECT_NEAR(sqrt_j2(update.stress), 0.0, 1e-9);
    EXPECT_NEAR(model.yield_function(update.stress), 0.0, 1e-6);
  }
}

TEST(DruckerPrager, StressScalingReturnsDeviatorToSurface) {
  const DruckerPrager model(soil(5e3, 30.0, 0.0));
  const double i1 = -300e3;
  const double strength = -model.alpha_phi() * i1 + model.k_c();
  // Outside the surface (e.g. after an elastic trial): √J2 = 2 × strength.
  Tensor stress = diagonal(i1 / 3.0 + strength, i1 / 3.0 - strength, i1 / 3.0);
  ASSERT_NEAR(sqrt_j2(stress), strength, 1e-9 * strength);
  stress(0, 0) += strength;
  stress(1, 1) -= strength;
  ASSERT_GT(model.yield_function(stress), 0.0);
  const StressUpdate update = model.update(stress, Tensor::Zero(), Tensor::Zero(), 1e-4);
  EXPECT_TRUE(update.stress_scaling);
  EXPECT_FALSE(update.tension_cracking);
  EXPECT_NEAR(update.stress.trace(), i1, 1e-9 * std::abs(i1));  // I1 kept
  EXPECT_NEAR(sqrt_j2(update.stress), strength, 1e-9 * strength);
  // Deviator direction kept: s_new = r s, r = 1/2.
  EXPECT_NEAR(update.stress(0, 0) - i1 / 3.0, strength, 1e-6 * strength);
  // Removed deviator Δs = s/2 is plastic: Δe_p = Δs / 2G.
  const double removed = strength;  // |Δs_xx| = |Δs_yy|
  const double expected = std::sqrt(2.0 / 3.0 * 2.0) * removed / (2.0 * model.shear_modulus());
  EXPECT_NEAR(update.plastic_shear_strain_increment, expected, 1e-9 * expected);
}

TEST(DruckerPragerReturnMapping, EndsOnSurfaceWithThePotentialsVolumeChange) {
  // A shear step far beyond the surface (the trial √J2 is several times the
  // strength): the stress ends on the surface, with I1 unchanged for ψ = 0
  // and lowered by 9 K α_ψ Δλ for ψ > 0 (Δσ = −Δλ (G s/√J2 + 3K α_ψ δ)).
  for (double psi : {0.0, 10.0, 30.0}) {
    const DruckerPrager model(soil(5e3, 30.0, psi, StressIntegration::return_mapping));
    const double i1 = -300e3;
    const Tensor stress = stress_on_surface(model, i1);
    const double dt = 1e-3;
    const StressUpdate update = model.update(stress, shear_rate(1e-2), Tensor::Zero(), dt);
    ASSERT_TRUE(update.plastic_flow);
    EXPECT_FALSE(update.tension_cracking);
    const double root_j2 = sqrt_j2(update.stress);
    EXPECT_NEAR(model.yield_function(update.stress), 0.0, 1e-9 * root_j2);
    const double multiplier = update.plastic_multiplier * dt;
    const double tan_psi = std::tan(psi * degree);
    const double alpha_psi = tan_psi / std::sqrt(9.0 + 12.0 * tan_psi * tan_psi);
    EXPECT_NEAR(update.stress.trace(), i1 - 9.0 * model.bulk_modulus() * alpha_psi * multiplier,
                1e-9 * std::abs(i1));
    // The trial deviator is a pure shear; so is the returned one.
    EXPECT_NEAR(update.stress(0, 0), update.stress(1, 1), 1e-9 * root_j2);
    EXPECT_NEAR(update.plastic_shear_strain_increment, multiplier / std::sqrt(3.0), 1e-12);
    if (psi > 0.0) EXPECT_LT(update.stress.trace(), i1);  // dilatancy relieves the compression
  }
}

// Simple shear at a constant rate of a stress on the surface whose deviator
// is orthogonal to the strain rate, ψ = 0 and no volume change: the
// strength stays k = −α_φ I1 + k_c and the deviator turns at constant size
// R = √2 k towards the rate's direction ê (ṡ = 2G (ė − (ŝ:ė) ŝ) on the
// surface). The angle θ between them follows dθ/dt = −(2G |ė| / R) sin θ,
// tan(θ/2) = tan(θ₀/2) exp(−2G |ė| t / R), so s(t) = R (cos θ ê + sin θ n̂₀).
// Over t the deviator turns from 90° to 15°. Both updates converge to it at
// first order (the error halves with the step) and are within 0.1 % of R at
// 4 000 steps. (In this smooth loading they are about as accurate as each
// other; where the return mapping is better is the column collapse, whose
// deposit it gives at cfl 0.4 as at 0.2: docs/performance.md.)
TEST(DruckerPragerReturnMapping, TurningShearAgainstClosedForm) {
  const double i1 = -300e3;
  const double rate = 1e-2;
  auto run = [&](StressIntegration integration, int n_steps, double total_time) {
    const DruckerPrager model(soil(5e3, 30.0, 0.0, integration));
    const double strength = -model.alpha_phi() * i1 + model.k_c();
    // n̂₀ = diag(1, 1, −2) / √6 (a K0-like deviator), |s| = R = √2 k.
    const double radius = std::sqrt(2.0) * strength;
    Tensor stress = diagonal(i1 / 3.0, i1 / 3.0, i1 / 3.0) + radius / std::sqrt(6.0) * diagonal(1.0, 1.0, -2.0);
    const double dt = total_time / n_steps;
    for (int n = 0; n < n_steps; ++n) stress = model.update(stress, shear_rate(rate), Tensor::Zero(), dt).stress;
    return stress;
  };
  const DruckerPrager reference_model(soil(5e3, 30.0, 0.0));
  const double strength = -reference_model.alpha_phi() * i1 + reference_model.k_c();
  const double radius = std::sqrt(2.0) * strength;
  const double G = reference_model.shear_modulus();
  const double rate_norm = std::sqrt(2.0) * rate;  // |ė| of ε̇_xy = ε̇_yx = rate
  // θ from 90° to 15°: 2G |ė| t / R = −ln tan(7.5°).
  const double total_time = -std::log(std::tan(7.5 * degree)) * radius / (2.0 * G * rate_norm);
  const double theta = 2.0 * std::atan(std::exp(-2.0 * G * rate_norm * total_time / radius));
  ASSERT_NEAR(theta, 15.0 * degree, 1e-12);
  Tensor expected = diagonal(i1 / 3.0, i1 / 3.0, i1 / 3.0) +
                    radius * std::sin(theta) / std::sqrt(6.0) * diagonal(1.0, 1.0, -2.0);
  expected(0, 1) = expected(1, 0) = radius * std::cos(theta) / std::sqrt(2.0);  // ê_xy = 1/√2

  for (StressIntegration integration : {StressIntegration::return_mapping, StressIntegration::explicit_rate}) {
    const double error_8 = (run(integration, 8, total_time) - expected).norm();
    const double error_16 = (run(integration, 16, total_time) - expected).norm();
    EXPECT_LT(error_8, 0.05 * radius);
    EXPECT_GT(error_8 / error_16, 1.7);
    EXPECT_LT(error_8 / error_16, 2.3);
    EXPECT_LT((run(integration, 4000, total_time) - expected).norm(), 1e-3 * radius);
  }
}

TEST(Jaumann, RigidRotationKeepsInvariants) {
  // A pre-stressed body spinning rigidly at Ω: L = [[0, −Ω], [Ω, 0]], so
  // ε̇ = 0 and ω̇ = L. The stress must rotate with the body: after a
  // rotation by angle θ = Ω t the tensor equals Q σ₀ Qᵀ and its principal
  // values do not change (integrated with small steps, first-order error).
  const LinearElastic model(10e6, 0.3);
  Tensor stress = diagonal(-200e3, -50e3, -80e3);
  stress(0, 1) = stress(1, 0) = 30e3;
  const Tensor initial = stress;
  const double omega = 2.0, dt = 1e-5;
  Tensor spin = Tensor::Zero();
  spin(0, 1) = -omega;
  spin(1, 0) = omega;
  const int n_steps = 20000;  // θ = 0.4 rad
  for (int n = 0; n < n_steps; ++n) stress = model.update(stress, Tensor::Zero(), spin, dt).stress;
  const double theta = omega * dt * n_steps;
  Tensor rotation = Tensor::Identity();
  rotation(0, 0) = rotation(1, 1) = std::cos(theta);
  rotation(0, 1) = -std::sin(theta);
  rotation(1, 0) = std::sin(theta);
  const Tensor expected = rotation * initial * rotation.transpose();
  EXPECT_LT((stress - expected).norm(), 1e-3 * initial.norm());
  Eigen::SelfAdjointEigenSolver<Tensor> before(initial), after(stress);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(after.eigenvalues()[k], before.eigenvalues()[k], 2e-3 * initial.norm());
  EXPECT_NEAR(stress.trace(), initial.trace(), 1e-6 * initial.norm());
}
