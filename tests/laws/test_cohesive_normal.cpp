// Normal law of a cohesive link (docs/model.md 1.4), driven on two equal C50 spheres with a packing
// gap: tri-linear tension path, secant unloading and reloading, stiff compression after damage,
// tensile rupture. delta = D - D_init is read from the driver's positions, so the expected
// values carry no error of their own beyond the rounding of D (about 1e-18 m).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pair_driver.hpp"

namespace cdem::lawtest {
namespace {

class NormalLaw : public ::testing::Test {
 protected:
  PairDriver p = cohesive_pair(kRadius, kRadius);
  double kn = p.constants.normal_stiffness;
  double zeta = p.settings.softening;
  double fp = p.peak_tension();        // T Sint
  double de = p.peak_opening();        // delta_e = T Sint / Kn
  double dmax = p.rupture_opening();   // (1 + zeta) delta_e
  double h = de / 50;                  // opening increment per step

  // docs/model.md 1.4 monotonic envelope: -Kn delta up to delta_e, then -(Kn/zeta)(delta_max - delta).
  double envelope(double delta) const { return delta <= de ? -kn * delta : -(kn / zeta) * (dmax - delta); }
  // 1e-9 relative, with a floor of 1e-12 of the peak for the values that pass through zero.
  double tol(double expected) const { return 1e-9 * std::abs(expected) + 1e-12 * fp; }
  const PairActions& open(double d) { return p.step({d, 0, 0}); }
};

TEST_F(NormalLaw, ParametersAreTheC50Ones) {
  // The numbers the rest of this file relies on: a gap makes D_init differ from Ra + Rb.
  EXPECT_DOUBLE_EQ(p.constants.initial_distance, 2 * kRadius + kGap);
  EXPECT_DOUBLE_EQ(zeta, 13.0);
  EXPECT_NEAR(fp, 3.65e6 * std::acos(-1.0) * kRadius * kRadius, 1e-9 * fp);
}

TEST_F(NormalLaw, MonotonicTensionReproducesTheTrilinearPathToRupture) {
  double min_force = 0, prev_delta = 0, prev_force = 0, before_delta = 0, before_force = 0;
  int broke_at = -1;
  for (int k = 1; k <= 800; ++k) {
    const PairActions a = open(h);
    const double d = p.opening();
    if (a.broke_now) {
      broke_at = k;
      EXPECT_GE(d, dmax * (1 - 1e-9)) << "broke before delta_max";
      EXPECT_LT(prev_delta, dmax) << "the previous step was already past delta_max";
      EXPECT_EQ(a.normal_force, 0.0);
      break;
    }
    ASSERT_LT(d, dmax * (1 + 1e-9)) << "the link survived past delta_max = (1 + zeta) delta_e";
    EXPECT_NEAR(a.normal_force, envelope(d), tol(envelope(d))) << "step " << k << " delta " << d;
    if (prev_delta > de * (1 + 1e-9)) {  // both points on the softening branch: slope -Kn/zeta on -Fn
      EXPECT_NEAR((a.normal_force - prev_force) / (d - prev_delta), kn / zeta, 1e-6 * kn / zeta) << k;
      EXPECT_EQ(p.history.state, InteractionState::damaged) << k;
    } else if (d < de * (1 - 1e-9)) {  // both on the elastic branch: slope Kn
      EXPECT_NEAR((a.normal_force - prev_force) / (d - prev_delta), -kn, 1e-6 * kn) << k;
      EXPECT_EQ(p.history.state, InteractionState::intact) << k;
    }
    EXPECT_EQ(a.force_b.y, 0.0);  // pure opening: no shear
    min_force = std::min(min_force, a.normal_force);
    before_delta = prev_delta;
    before_force = prev_force;
    prev_delta = d;
    prev_force = a.normal_force;
  }
  ASSERT_GT(broke_at, 0) << "never broke";
  // Peak -T Sint, reached at delta_e (step 50 lands on delta_e to within rounding).
  EXPECT_NEAR(min_force, -fp, 1e-9 * fp);
  // The softening line extrapolated from its last two points is zero at (1 + zeta) delta_e.
  const double zero = prev_delta - prev_force * (prev_delta - before_delta) / (prev_force - before_force);
  EXPECT_NEAR(zero, (1 + zeta) * fp / kn, 1e-7 * dmax);
  EXPECT_EQ(p.history.state, InteractionState::broken);
  EXPECT_EQ(p.history.failure, FailureMode::tensile);
}

TEST_F(NormalLaw, PeakIsAtDeltaE) {
  // Land one step exactly on delta_e, then one step of 1e-3 delta_e either side.
  open(de);
  EXPECT_NEAR(p.actions.normal_force, -fp, 1e-9 * fp);
  EXPECT_EQ(p.history.state, InteractionState::intact);
  open(1e-3 * de);
  EXPECT_NEAR(p.actions.normal_force, -fp + (kn / zeta) * 1e-3 * de, 1e-9 * fp);  // softening side
  EXPECT_EQ(p.history.state, InteractionState::damaged);
}

TEST_F(NormalLaw, PrePeakUnloadingIsElasticAndUndamaged) {
  for (int k = 0; k < 30; ++k) open(h);  // 0.6 delta_e
  const double kappa = p.opening();
  for (int k = 0; k < 45; ++k) {  // back to -0.3 delta_e
    open(-h);
    EXPECT_NEAR(p.actions.normal_force, -kn * p.opening(), tol(kn * p.opening())) << k;
    EXPECT_EQ(p.history.state, InteractionState::intact);
  }
  for (int k = 0; k < 45; ++k) {
    open(h);
    EXPECT_NEAR(p.actions.normal_force, -kn * p.opening(), tol(kn * p.opening())) << k;
  }
  EXPECT_DOUBLE_EQ(p.history.max_opening, kappa);
  EXPECT_EQ(cohesive_damage(p.history.max_opening, kn, fp, zeta), 0.0);
}

TEST_F(NormalLaw, SofteningUnloadsOnTheSecantAndReloadsToTheEnvelope) {
  for (int k = 0; k < 310; ++k) open(h);  // kappa = 6.2 delta_e, 40 % of the way to delta_max
  ASSERT_EQ(p.history.state, InteractionState::damaged);
  const double kappa = p.opening();
  EXPECT_DOUBLE_EQ(p.history.max_opening, kappa);
  const double kn2 = (kn / zeta) * (dmax - kappa) / kappa;  // docs/model.md 1.4 secant
  ASSERT_LT(kn2, 0.2 * kn);
  EXPECT_NEAR(cohesive_damage(kappa, kn, fp, zeta), 1 - kn2 / kn, 1e-12);

  // Unloading: Fn = -Kn2 delta, a straight line through the origin (damage, no plastic opening).
  double prev_d = kappa, prev_f = p.actions.normal_force;
  for (int k = 0; k < 310; ++k) {
    open(-h);
    const double d = p.opening(), f = p.actions.normal_force;
    if (d > 0) {
      EXPECT_NEAR(f, -kn2 * d, tol(kn2 * d)) << "unloading step " << k;
      EXPECT_NEAR((f - prev_f) / (d - prev_d), -kn2, 1e-6 * kn2) << k;
    }
    EXPECT_EQ(p.history.state, InteractionState::damaged);
    EXPECT_DOUBLE_EQ(p.history.max_opening, kappa);
    prev_d = d;
    prev_f = f;
  }
  EXPECT_NEAR(p.opening(), 0.0, 1e-6 * de);
  EXPECT_NEAR(p.actions.normal_force, 0.0, 1e-6 * fp) << "the secant must return to the origin";

  // Compression after damage: the undamaged Kn (crack closure), not Kn2.
  for (int k = 0; k < 50; ++k) {
    open(-h);
    const double d = p.opening();
    if (d < -0.5 * h) {
      EXPECT_NEAR(p.actions.normal_force / -d, kn, 1e-9 * kn) << "compression step " << k;
    }
  }
  EXPECT_GT(p.actions.normal_force, 0.9 * fp);  // -Kn2 delta would be about 0.1 of this

  // Reloading: compression line back to 0, then the secant up to kappa, then the envelope.
  for (int k = 0; k < 360; ++k) {
    open(h);
    const double d = p.opening(), f = p.actions.normal_force;
    const double expected = d <= 0 ? -kn * d : -kn2 * d;
    EXPECT_NEAR(f, expected, tol(expected)) << "reloading step " << k << " delta " << d;
  }
  EXPECT_NEAR(p.actions.normal_force, envelope(kappa), 1e-6 * fp) << "the secant meets the envelope at kappa";
  for (int k = 0; k < 100; ++k) {
    open(h);
    const double d = p.opening();
    EXPECT_NEAR(p.actions.normal_force, envelope(d), tol(envelope(d))) << "past kappa, step " << k;
    EXPECT_DOUBLE_EQ(p.history.max_opening, d);
  }
  EXPECT_EQ(p.history.state, InteractionState::damaged);
}

TEST_F(NormalLaw, SecantStiffnessDependsOnTheLargestOpening) {
  // Unloading from just past the peak, from mid-softening and from near rupture: Kn2 of kappa.
  for (double fraction : {1.5, 7.0, 13.5}) {
    PairDriver q = cohesive_pair(kRadius, kRadius);
    q.step({fraction * de, 0, 0});
    const double kappa = q.opening(), kn2 = (kn / zeta) * (dmax - kappa) / kappa;
    ASSERT_EQ(q.history.state, InteractionState::damaged) << fraction;
    for (double back : {0.9, 0.5, 0.1}) {
      q.step({-(1 - back) * kappa - (q.opening() - kappa), 0, 0});  // to back * kappa
      EXPECT_NEAR(q.actions.normal_force, -kn2 * q.opening(), tol(kn2 * q.opening()))
          << "kappa / delta_e = " << fraction << ", delta / kappa = " << back;
    }
  }
}

TEST_F(NormalLaw, RuptureLeavesABrokenLinkWithNoTension) {
  open(dmax * (1 - 1e-6));  // just before delta_max: tiny tension left
  ASSERT_FALSE(p.actions.broke_now);
  EXPECT_NEAR(p.actions.normal_force, -(kn / zeta) * dmax * 1e-6, 1e-6 * fp);
  EXPECT_LT(p.actions.normal_force, 0.0);
  open(2e-6 * dmax);
  EXPECT_TRUE(p.actions.broke_now);
  EXPECT_EQ(p.history.state, InteractionState::broken);
  EXPECT_EQ(p.history.failure, FailureMode::tensile);
  // Every later opening, however small, carries no force at all.
  for (int k = 0; k < 100; ++k) {
    open(-dmax / 99);  // closes back to about -0.01 delta_max
    EXPECT_FALSE(p.actions.broke_now);
    EXPECT_GE(p.actions.normal_force, 0.0) << "tension after rupture, step " << k;
    if (p.opening() >= 0) {
      EXPECT_EQ(norm(p.actions.force_b), 0.0) << k;
    }
  }
  // A closed crack carries compression with Kn about D_init (docs/model.md 1.5).
  ASSERT_LT(p.opening(), 0.0);
  EXPECT_NEAR(p.actions.normal_force, -kn * p.opening(), 1e-9 * kn * -p.opening());
  open(2 * dmax);
  EXPECT_EQ(p.actions.normal_force, 0.0);
  EXPECT_EQ(p.history.state, InteractionState::broken);
}

}  // namespace
}  // namespace cdem::lawtest
