// Energy balance of one link of equal spheres (energy.hpp against the work of the actions).
// The driver accumulates the work it does on the spheres, W = -sum 1/2 (A_before + A_after) . du
// over forces and torques (trapezoid rule). Along a step the law's actions are linear in the
// increment whenever n is fixed, or b moves on a circle about a (the chord is then orthogonal to
// n_old + n_new, so the trapezoid is exact for the normal force too): W must then equal the
// stored energy E to rounding (1e-9 of the largest E). With n turning under a general motion the
// balance holds to first order in the step (test CombinedElasticPathConvergesToBalance).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pair_driver.hpp"

namespace cdem::lawtest {
namespace {

const Vec3 kZ{0, 0, 1}, kY{0, 1, 0};

// Runs `steps` identical increments and returns the largest |W - E| seen; updates `largest`.
double run_balance(PairDriver& p, int steps, const Vec3& du_b, const Vec3& dtheta_a, const Vec3& dtheta_b,
                   double& largest) {
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    p.step(du_b, dtheta_a, dtheta_b);
    largest = std::max(largest, p.elastic_energy());
    worst = std::max(worst, std::abs(p.work - p.elastic_energy()));
  }
  return worst;
}

TEST(EnergyLaw, NormalElasticPath) {
  PairDriver p = cohesive_pair(kRadius, kRadius);
  const double de = p.peak_opening(), kn = p.constants.normal_stiffness;
  double largest = 0, worst = 0;
  worst = std::max(worst, run_balance(p, 50, {-0.01 * de, 0, 0}, {}, {}, largest));  // to -delta_e/2
  EXPECT_NEAR(p.elastic_energy(), 0.5 * kn * 0.25 * de * de, 1e-9 * kn * de * de);
  worst = std::max(worst, run_balance(p, 140, {0.01 * de, 0, 0}, {}, {}, largest));  // to 0.9 delta_e
  EXPECT_NEAR(p.elastic_energy(), 0.5 * kn * 0.81 * de * de, 1e-9 * kn * de * de);
  worst = std::max(worst, run_balance(p, 90, {-0.01 * de, 0, 0}, {}, {}, largest));  // back to 0
  EXPECT_LT(worst, 1e-9 * largest);
  EXPECT_NEAR(p.work, 0.0, 1e-9 * largest);
  EXPECT_EQ(p.history.state, InteractionState::intact);
}

TEST(EnergyLaw, ShearElasticPathOnACircle) {
  // Held closure (Fn > 0), then b slides around a at constant D and back.
  PairDriver p = cohesive_pair(kRadius, kRadius);
  double largest = 0;
  run_balance(p, 20, {-0.5 * p.peak_opening() / 20, 0, 0}, {}, {}, largest);
  const double dphi = 0.5 * p.constants.interaction_area * p.settings.cohesion /
                      (p.constants.shear_stiffness * p.distance()) / 500;
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {  // out 500, back 500
    p.orbit_b(k < 500 ? dphi : -dphi);
    largest = std::max(largest, p.elastic_energy());
    worst = std::max(worst, std::abs(p.work - p.elastic_energy()));
    if (k == 499) {
      const double fs = norm(p.shear_on_b());
      EXPECT_GT(0.5 * fs * fs / p.constants.shear_stiffness, 0.9 * p.elastic_energy()) << "shear dominates";
    }
  }
  // The carry Fs - Fs x (n_old x n_new) is first order: |Fs| grows by dphi^2/2 per step, so
  // W and E may part by about 1000 dphi^2 (1.5e-8) of E on this path.
  EXPECT_LT(worst, (1e-9 + 1000 * dphi * dphi) * largest);
  EXPECT_NEAR(norm(p.shear_on_b()), 0.0, 1e-6 * p.constants.interaction_area * p.settings.cohesion);
}

TEST(EnergyLaw, RollingElasticPathStoresKrThetaSquared) {
  // A spins about z and B about -y, below the rolling yield, then back: E = Kr |theta_r|^2 plus
  // the shear energy of the contact-point slip the spins also make.
  PairDriver p = cohesive_pair(kRadius, kRadius);
  const double dtheta = 0.8 * p.yield_rolling_angle() / 200;  // |theta_r| ends at 0.8 yield / sqrt(2)
  double largest = 0, worst = 0;
  worst = std::max(worst, run_balance(p, 200, {}, dtheta * kZ, -dtheta * kY, largest));
  ASSERT_LT(norm(p.moment_on_b()), p.constants.plastic_moment) << "must stay elastic";
  const double kr = p.constants.rolling_stiffness, ks = p.constants.shear_stiffness;
  const double theta = norm(p.history.elastic_rolling_angle);  // elastic: theta_e = theta_r
  EXPECT_NEAR(theta, 0.5 * std::sqrt(2.0) * 200 * dtheta, 1e-9 * theta);  // half the relative rotation
  const double shear = norm(p.history.shear_force);
  EXPECT_NEAR(p.elastic_energy(), kr * theta * theta + 0.5 * shear * shear / ks, 1e-9 * p.elastic_energy());
  EXPECT_GT(kr * theta * theta, 0.1 * p.elastic_energy()) << "the rolling part must be tested";
  worst = std::max(worst, run_balance(p, 200, {}, -dtheta * kZ, dtheta * kY, largest));
  EXPECT_LT(worst, 1e-9 * largest);
  EXPECT_NEAR(p.work, 0.0, 1e-9 * largest);
}

TEST(EnergyLaw, CombinedElasticPathConvergesToBalance) {
  // Closure, slide along y (n turns by ~2e-3 rad) and both spins at once, out and back. With n
  // turning, the increments are evaluated on the new normal with mid-step velocities: the balance
  // then holds to first order in the step (about 1e-7 of E for 500 steps here, 5e-8 for 1000),
  // and must halve when the step is halved. A wrong sign or factor in an action or in energy.hpp
  // (say 1/2 Kr |theta|^2 stored, or a torque on the wrong sphere) would leave an O(1) residual
  // that does not converge.
  auto run = [](int steps) {
    PairDriver p = cohesive_pair(kRadius, kRadius);
    const double de = p.peak_opening(), slip = 0.3 * p.constants.interaction_area * p.settings.cohesion /
                                                  p.constants.shear_stiffness;
    const double roll = 0.4 * p.yield_rolling_angle();
    double largest = 0, worst = 0;
    const Vec3 du{-0.5 * de / steps, slip / steps, 0}, wa = (roll / steps) * kZ, wb = (-roll / steps) * kY;
    worst = std::max(worst, run_balance(p, steps, du, wa, wb, largest));
    EXPECT_NE(norm(p.moment_on_b()), 0.0);
    EXPECT_NE(norm(p.history.shear_force), 0.0);
    worst = std::max(worst, run_balance(p, steps, -du, -wa, -wb, largest));
    EXPECT_EQ(p.history.state, InteractionState::intact);
    EXPECT_LT(p.elastic_energy(), 1e-9 * largest) << "back at the start: nothing stored";
    return worst / largest;
  };
  const double coarse = run(500), fine = run(1000);
  EXPECT_LT(coarse, 3e-7);
  EXPECT_LT(fine, 0.6 * coarse);
  EXPECT_GT(fine, 0.4 * coarse);
}

TEST(EnergyLaw, SofteningDissipatesTheAreaAboveTheSecant) {
  PairDriver p = cohesive_pair(kRadius, kRadius);
  const double de = p.peak_opening(), dmax = p.rupture_opening(), kn = p.constants.normal_stiffness;
  const double zeta = p.settings.softening, h = de / 50;
  for (int k = 0; k < 250; ++k) p.step({h, 0, 0});  // kappa = 5 delta_e, on the envelope
  const double kappa = p.opening(), kn2 = (kn / zeta) * (dmax - kappa) / kappa;
  // Stored: 1/2 Kn2 kappa^2 on the secant. Done: the area under the envelope up to kappa.
  const double area = 0.5 * kn * de * de + (kn / (2 * zeta)) * ((dmax - de) * (dmax - de) - (dmax - kappa) * (dmax - kappa));
  EXPECT_NEAR(p.elastic_energy(), 0.5 * kn2 * kappa * kappa, 1e-9 * area);
  EXPECT_NEAR(p.work, area, 1e-9 * area);
  for (int k = 0; k < 125; ++k) p.step({-h, 0, 0});  // half way back down the secant
  EXPECT_NEAR(p.elastic_energy(), 0.5 * kn2 * p.opening() * p.opening(), 1e-9 * area);
  EXPECT_NEAR(p.work - p.elastic_energy(), area - 0.5 * kn2 * kappa * kappa, 1e-9 * area) << "dissipated";
}

// normal_dissipated_energy closes the balance: the work done on the link is what it stores plus what
// it dissipated, on the envelope, down the secant, and once broken (the whole triangle).
TEST(EnergyLaw, DissipatedEnergyIsTheWorkLessTheStoredEnergy) {
  PairDriver p = cohesive_pair(kRadius, kRadius);
  const double de = p.peak_opening(), dmax = p.rupture_opening(), h = de / 50;
  const double triangle = 0.5 * p.settings.tension_cutoff * p.constants.interaction_area * dmax;
  auto dissipated = [&] { return normal_dissipated_energy(p.constants, p.settings, p.history); };
  for (int k = 0; k < 40; ++k) p.step({h, 0, 0});  // before the peak: nothing dissipated
  EXPECT_EQ(dissipated(), 0.0);
  for (int k = 0; k < 210; ++k) p.step({h, 0, 0});  // kappa = 5 delta_e
  EXPECT_NEAR(p.work - p.elastic_energy(), dissipated(), 1e-9 * triangle);
  EXPECT_GT(dissipated(), 0.0);
  for (int k = 0; k < 125; ++k) p.step({-h, 0, 0});  // unloading dissipates nothing more
  EXPECT_NEAR(p.work - p.elastic_energy(), dissipated(), 1e-9 * triangle);
  const double before = dissipated();
  for (int k = 0; k < 125; ++k) p.step({h, 0, 0});  // reloading up the secant neither
  EXPECT_NEAR(dissipated(), before, 1e-12 * triangle);
  while (p.history.state != InteractionState::broken) p.step({h, 0, 0});
  EXPECT_EQ(p.history.failure, FailureMode::tensile);
  EXPECT_DOUBLE_EQ(dissipated(), triangle);
  EXPECT_NEAR(p.work, triangle, 0.01 * triangle);  // the last step overshoots delta_max by < h
}

TEST(EnergyLaw, NothingStoredByAnOpenBrokenLinkOrAnApartPair) {
  PairDriver p = cohesive_pair(kRadius, kRadius);
  p.step({1.01 * p.rupture_opening(), 0, 0});
  ASSERT_EQ(p.history.state, InteractionState::broken);
  EXPECT_EQ(p.elastic_energy(), 0.0);
  PairDriver q = contact_pair(kRadius, kRadius, 1e-6);
  q.step({});
  EXPECT_EQ(q.elastic_energy(), 0.0);
}

}  // namespace
}  // namespace cdem::lawtest
