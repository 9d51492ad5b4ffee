// Moment Transfer Law (docs/model.md 1.7, Eqs. 5-12) on a C50 link of equal spheres, n = +x. Spinning
// a about z by dtheta rolls the contact point by dtheta_r = dtheta/2 about z (Eq. 6 for equal
// radii), so the moment-angle curve can be driven exactly.
// Below the yield the elastic rolling angle theta_e that the law keeps is theta_r itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pair_driver.hpp"

namespace cdem::lawtest {
namespace {

const Vec3 kZ{0, 0, 1}, kY{0, 1, 0}, kX{1, 0, 0};

// The MTL moment on b read from the torques alone: Tb minus the torque of F at the contact point.
Vec3 torque_b_without_force(const PairDriver& p) {
  const double rb = p.radius_b + 0.5 * (p.distance() - p.radius_a - p.radius_b);
  return p.torque_on_b() - cross(-rb * p.normal(), p.force_on_b());
}

TEST(RollingMtl, SpinningOneSphereGivesHalfTheRelativeRotation) {
  PairDriver p = cohesive_pair(kRadius, kRadius);
  p.step({}, 1e-4 * kZ, {});  // A spins by 1e-4 rad about z, B is fixed
  EXPECT_NEAR(norm(p.history.elastic_rolling_angle), 5e-5, 1e-9 * 5e-5);
  EXPECT_NEAR(relative_gap(p.history.elastic_rolling_angle, 5e-5 * kZ, 5e-5), 0.0, 1e-9);
  // The same total in 100 steps.
  PairDriver q = cohesive_pair(kRadius, kRadius);
  for (int k = 0; k < 100; ++k) q.step({}, 1e-6 * kZ, {});
  EXPECT_NEAR(relative_gap(q.history.elastic_rolling_angle, 5e-5 * kZ, 5e-5), 0.0, 1e-9);
  // Opposite spins are pure rolling: theta_r is half of the 2e-4 relative rotation, and no shear.
  PairDriver r = cohesive_pair(kRadius, kRadius);
  r.step({}, 1e-4 * kZ, -1e-4 * kZ);
  EXPECT_NEAR(relative_gap(r.history.elastic_rolling_angle, 1e-4 * kZ, 1e-4), 0.0, 1e-9);
  EXPECT_NEAR(norm(r.shear_on_b()), 0.0, 1e-9 * r.constants.shear_stiffness * kRadius * 1e-4);
  // Equal spins are pure sliding for equal radii: shear, no rolling.
  PairDriver s = cohesive_pair(kRadius, kRadius);
  s.step({}, 1e-4 * kZ, 1e-4 * kZ);
  EXPECT_NEAR(norm(s.history.elastic_rolling_angle), 0.0, 1e-15);
  EXPECT_GT(norm(s.shear_on_b()), 0.0);
  // Spin about the normal is torsion, which the MTL ignores.
  PairDriver t = cohesive_pair(kRadius, kRadius);
  t.step({}, 1e-4 * kX, {});
  EXPECT_EQ(norm(t.actions.rolling_moment), 0.0);
}

TEST(RollingMtl, MomentResistsRolling) {
  // Fix B, rotate A about t = z (perpendicular to n = x): Ta . t < 0 (docs/model.md 1.7 unit test).
  for (double ks_factor : {1.0, 0.0}) {  // Ks = 0 isolates the MTL from the shear-force torque
    PairDriver p = cohesive_pair(kRadius, kRadius);
    p.constants.shear_stiffness *= ks_factor;
    for (int k = 0; k < 10; ++k) p.step({}, 1e-5 * kZ, {});
    EXPECT_LT(dot(p.torque_on_a(), kZ), 0.0);
    EXPECT_LT(dot(-p.moment_on_b(), kZ), 0.0) << "the MTL part alone must resist";
    EXPECT_GT(dot(p.moment_on_b(), kZ), 0.0) << "and drag b along";
    if (ks_factor == 0) {
      EXPECT_NEAR(dot(p.torque_on_a(), kZ), -p.constants.rolling_stiffness * 5e-5, 1e-6);
    }
  }
  // The same about y: the resisting direction follows the rolling direction.
  PairDriver p = cohesive_pair(kRadius, kRadius);
  p.step({}, 1e-5 * kY, {});
  EXPECT_LT(dot(-p.moment_on_b(), kY), 0.0);
  EXPECT_NEAR(relative_gap(torque_b_without_force(p), p.moment_on_b(), norm(p.moment_on_b())), 0.0, 1e-9);
}

TEST(RollingMtl, ElasticPlasticCycleWithReversalThroughZero) {
  PairDriver p = cohesive_pair(kRadius, kRadius);
  const double kr = p.constants.rolling_stiffness, mplas = p.constants.plastic_moment;
  const double yield = p.yield_rolling_angle();
  const double dtr = yield / 50;  // rolling increment per step (A spins by twice that)
  double theta = 0, prev_m = 0;
  // Signed path of theta_r along z: 0 -> +3 yield -> -3 yield -> +1 yield.
  struct Leg { int steps; double sign; };
  const Leg legs[] = {{150, +1}, {300, -1}, {200, +1}};
  double plastic = 0;  // 1D reference: theta_p
  int leg_index = 0;
  for (const Leg& leg : legs) {
    for (int k = 0; k < leg.steps; ++k) {
      p.step({}, 2 * leg.sign * dtr * kZ, {});
      theta += leg.sign * dtr;
      const double m = dot(p.moment_on_b(), kZ);
      EXPECT_NEAR(norm(p.moment_on_b() - m * kZ), 0.0, 1e-12 * mplas) << "in-plane path, z moment only";
      // 1D elastic-perfectly-plastic reference.
      double trial = kr * (theta - plastic);
      if (std::abs(trial) > mplas) {
        plastic = theta - std::copysign(mplas, trial) / kr;
        trial = std::copysign(mplas, trial);
      }
      EXPECT_NEAR(m, trial, 1e-7 * mplas) << "leg " << leg_index << " step " << k;
      EXPECT_LE(std::abs(m), mplas * (1 + 1e-12)) << "above the plateau";
      EXPECT_LE(std::abs(m - prev_m), kr * dtr * (1 + 1e-9)) << "jump, leg " << leg_index << " step " << k;
      if (leg_index == 0 && theta < yield * (1 - 1e-9)) {
        EXPECT_NEAR(m, kr * theta, 1e-9 * kr * theta) << "elastic slope Kr";
      }
      if (leg_index == 0 && theta > yield * (1 + 1e-6)) {
        EXPECT_NEAR(m, mplas, 1e-12 * mplas) << "plateau";
      }
      if (leg_index == 1 && k < 100) {  // the first 2 yield of reversal are elastic: slope Kr
        EXPECT_NEAR(m - prev_m, -kr * dtr, 1e-6 * kr * dtr) << "unloading slope, step " << k;
      }
      prev_m = m;
    }
    if (leg_index == 0) {  // after the plateau theta_p = theta_r - Mplas/Kr = 2 yield: theta_e is back at 1 yield
      EXPECT_NEAR(plastic, 2 * yield, 1e-9 * yield);
      EXPECT_NEAR(relative_gap(p.history.elastic_rolling_angle, (theta - plastic) * kZ, yield), 0.0, 1e-7);
    }
    ++leg_index;
  }
  EXPECT_NEAR(theta, yield, 1e-9 * yield);
  EXPECT_NEAR(dot(p.moment_on_b(), kZ), kr * (theta - plastic), 1e-7 * mplas);
}

TEST(RollingMtl, ReversalThroughZeroInAnotherDirectionHasNoJump) {
  // Plastic rolling about z, back exactly through theta_r = 0, then on along y. The scalar-norm
  // form of Eqs. 8-9 flips the moment there by 2 Kr theta_p; the vector form must not.
  PairDriver p = cohesive_pair(kRadius, kRadius);
  const double kr = p.constants.rolling_stiffness, mplas = p.constants.plastic_moment;
  const double dtr = p.yield_rolling_angle() / 50;
  Vec3 prev = {}, total = {};  // total: theta_r, which the law does not keep
  double largest_jump = 0;
  auto roll = [&](const Vec3& axis, int steps) {
    for (int k = 0; k < steps; ++k) {
      p.step({}, 2 * dtr * axis, {});
      total += dtr * axis;
      largest_jump = std::max(largest_jump, norm(p.moment_on_b() - prev) / (kr * dtr));
      EXPECT_LE(norm(p.moment_on_b()), mplas * (1 + 1e-12));
      prev = p.moment_on_b();
    }
  };
  roll(kZ, 150);
  roll(-kZ, 150);
  ASSERT_NEAR(norm(total), 0.0, 1e-9 * dtr) << "theta_r went back through zero";
  // From 3 yield down to 0: elastic to -Mplas at 1 yield, then plastic again (theta_p = +1 yield),
  // so theta_e = theta_r - theta_p = -1 yield.
  EXPECT_NEAR(relative_gap(p.moment_on_b(), -mplas * kZ, mplas), 0.0, 1e-7) << "M = -Kr theta_p";
  EXPECT_NEAR(relative_gap(p.history.elastic_rolling_angle, -50 * dtr * kZ, 50 * dtr), 0.0, 1e-7);
  roll(kY, 200);
  EXPECT_LE(largest_jump, 1 + 1e-9);
  EXPECT_NEAR(norm(p.moment_on_b()), mplas, 1e-9 * mplas);
}

TEST(RollingMtl, DisabledMtlGivesNoMoment) {
  Material m;
  m.mtl.enabled = false;
  PairDriver p = cohesive_pair(kRadius, kRadius, kGap, m);
  for (int k = 0; k < 100; ++k) p.step({}, 1e-5 * kZ, -1e-5 * kY);
  EXPECT_EQ(norm(p.actions.rolling_moment), 0.0);
  EXPECT_NEAR(norm(torque_b_without_force(p)), 0.0, 1e-12 * norm(p.torque_on_b()));
  // The enabled law, same path: a moment.
  PairDriver q = cohesive_pair(kRadius, kRadius);
  for (int k = 0; k < 100; ++k) q.step({}, 1e-5 * kZ, -1e-5 * kY);
  EXPECT_GT(norm(q.actions.rolling_moment), 0.1 * q.constants.plastic_moment);
}

TEST(RollingMtl, ContactsCarryTheMtl) {
  PairDriver p = contact_pair(kRadius, kRadius, -1e-6);  // overlapping, never linked
  p.step({});                                            // creation step
  ASSERT_EQ(p.history.state, InteractionState::contact);
  for (int k = 0; k < 10; ++k) p.step({}, 1e-5 * kZ, {});
  const double kr = p.constants.rolling_stiffness;
  // Contact Kr uses D_ref = Ra + Rb (Eq. 11 CHOICE); with the half-gap rule ra = rb, theta_r = 5e-5.
  EXPECT_NEAR(kr, 5 * 30e9 * std::acos(-1.0) * std::pow(kRadius, 4) / 4 / (2 * kRadius), 1e-9 * kr);
  EXPECT_NEAR(relative_gap(p.moment_on_b(), kr * 5e-5 * kZ, kr * 5e-5), 0.0, 1e-9);
  EXPECT_LT(dot(-p.moment_on_b(), kZ), 0.0);
}

TEST(RollingMtl, UnequalRadiiSlidingAlsoRolls) {
  // docs/model.md 1.7: for ra != rb the (ra - rb)(n - n') term makes pure sliding roll the contact
  // point. b orbits a without spinning; with equal radii that is no rolling at all.
  PairDriver unequal = cohesive_pair(kRadius, 0.5 * kRadius);
  PairDriver equal = cohesive_pair(kRadius, kRadius);
  for (int k = 0; k < 10; ++k) {
    unequal.orbit_b(1e-6);
    equal.orbit_b(1e-6);
  }
  EXPECT_EQ(norm(equal.history.elastic_rolling_angle), 0.0);
  // dUr = 1/2 (ra - rb)(n - n'), |n - n'| = dphi, theta_r = |dUr| / rbar per step, rbar = D/2.
  const double ra = kRadius + 0.5 * kGap, rb = 0.5 * kRadius + 0.5 * kGap;
  const double expected = 10 * 0.5 * (ra - rb) * 1e-6 / (0.5 * (ra + rb));
  EXPECT_NEAR(norm(unequal.history.elastic_rolling_angle), expected, 1e-6 * expected);
}

}  // namespace
}  // namespace cdem::lawtest
