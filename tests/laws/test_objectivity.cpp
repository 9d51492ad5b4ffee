// Objectivity of the whole law (docs/model.md 1.5 and 1.7): a pair loaded in compression, shear and
// rolling (past the rolling yield, then partly unloaded, so that theta_p != 0 and the elastic
// rolling angle theta_e = theta_r - theta_p is shorter than theta_r) is moved rigidly.
// Unequal radii (6 and 4 mm), because the sign of the (ra - rb)(n - n') term of Eq. 5 only shows
// there. A rigid motion must change neither Fn, |Fs| nor |M|, and the vectors must turn with
// the pair. Swapping a and b must give equal and opposite actions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pair_driver.hpp"

namespace cdem::lawtest {
namespace {

constexpr double kRa = 6e-3, kRb = 4e-3;

// Normal closure, then shear (b slides along y), then rolling (a spins about y, then back a little).
// Returns the largest |Mr| on the way.
double load(PairDriver& p) {
  const double de = p.peak_opening();
  for (int k = 0; k < 50; ++k) p.step({-0.5 * de / 50, 0, 0});
  const double slide = 0.3 * p.constants.interaction_area * p.settings.cohesion / p.constants.shear_stiffness;
  for (int k = 0; k < 100; ++k) p.step({0, slide / 100, 0});
  double largest = 0;
  for (int k = 0; k < 100; ++k) largest = std::max(largest, norm(p.step({}, {0, 8e-6, 0}, {}).rolling_moment));
  for (int k = 0; k < 30; ++k) p.step({}, {0, -4e-6, 0}, {});
  return largest;
}

PairDriver loaded_pair(double ra = kRa, double rb = kRb, double* largest_moment = nullptr) {
  PairDriver p = cohesive_pair(ra, rb);
  const double largest = load(p);
  if (largest_moment) *largest_moment = largest;
  return p;
}

struct Snapshot {
  double fn, fs, m;
  Vec3 shear, moment, torque_a, torque_b, elastic;
};

Snapshot snapshot(const PairDriver& p) {
  return {p.actions.normal_force, norm(p.shear_on_b()), norm(p.moment_on_b()), p.shear_on_b(),
          p.moment_on_b(),        p.torque_on_a(),      p.torque_on_b(),       p.history.elastic_rolling_angle};
}

TEST(ObjectivityLaw, LoadedPairIsLoadedInEveryMode) {
  double largest_moment = 0;
  const PairDriver p = loaded_pair(kRa, kRb, &largest_moment);
  const Snapshot s = snapshot(p);
  EXPECT_NEAR(s.fn, 0.5 * p.peak_tension(), 0.01 * p.peak_tension());            // compression
  EXPECT_GT(s.fs, 0.25 * p.constants.interaction_area * p.settings.cohesion);     // shear
  EXPECT_GT(s.m, 0.5 * p.constants.plastic_moment);                               // rolling, unloaded
  EXPECT_LT(s.m, 0.95 * p.constants.plastic_moment);                              //   from the plateau
  EXPECT_NEAR(largest_moment, p.constants.plastic_moment, 1e-9 * p.constants.plastic_moment);  // theta_p != 0
  EXPECT_EQ(p.history.state, InteractionState::intact);
}

TEST(ObjectivityLaw, RigidTranslationChangesNothing) {
  PairDriver p = loaded_pair();
  const Snapshot before = snapshot(p);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 du{3e-7, -2e-7, 1e-7};  // 0.37 mm in all, both spheres, no spin
    p.move(du, du, {}, {});
  }
  const Snapshot now = snapshot(p);
  EXPECT_NEAR(now.fn, before.fn, 1e-10 * before.fn);
  EXPECT_LT(relative_gap(now.shear, before.shear, before.fs), 1e-10);
  EXPECT_LT(relative_gap(now.moment, before.moment, before.m), 1e-10);
  EXPECT_LT(relative_gap(now.torque_a, before.torque_a, norm(before.torque_a)), 1e-10);
  EXPECT_LT(relative_gap(now.torque_b, before.torque_b, norm(before.torque_b)), 1e-10);
  EXPECT_LT(relative_gap(now.elastic, before.elastic, norm(before.elastic)), 1e-10);
}

// Discrete error bounds under a rigid rotation by `total` rad about the unit axis k, in steps of
// dth (the law is first order in dth, so each bound is C total dth):
//  * carrying a vector v with v - v x (n_old x n_new) - v x (twist n): |error| <= dth^2 |v| per step;
//  * shear: positions at t with mid-step velocities leave dUs = (D/2) dth^2 (k.n) k_perp per step
//    (zero when k is normal to n), so Fs drifts by Ks (D/2) dth^2 |k.n| |k_perp| per step;
//  * rolling (Eq. 5): dUr = -1/2 (ra - rb)(1 - cos dth) k x (k x n): |dtheta_r| <= (|ra - rb| / 4 rbar)
//    |k_perp| dth^2 per step (docs/model.md: "a rigid rotation gives |dUr| = O(dtheta^2)").
// The geometric terms get a 25 % margin, rounding 1e-9. With the wrong sign on (ra - rb)(n - n'),
// a missing twist or a missing n_old x n_new term the errors would be 10 to 1e4 times the bound.
struct RotationCheck {
  double fn_error = 0, shear_error = 0, moment_error = 0, torque_error = 0;  // |now - R before|
  double shear_bound = 0, moment_bound = 0, torque_bound = 0;
  double fs = 0, m = 0;  // magnitudes before
};

RotationCheck rigid_rotation_check(double ra, double rb, const Vec3& axis, const Vec3& centre, double total,
                                   int steps) {
  PairDriver p = loaded_pair(ra, rb);
  const Snapshot before = snapshot(p);
  const double dth = total / steps, d = p.distance(), rbar = 0.5 * d;
  const double branch_a = ra + 0.5 * (d - ra - rb), branch_b = rb + 0.5 * (d - ra - rb);
  const Vec3 n = p.normal();
  const double k_dot_n = std::abs(dot(axis, n)), k_perp = norm(cross(axis, n));
  const double theta_e = norm(p.history.elastic_rolling_angle);
  RotationCheck c;
  c.fs = before.fs;
  c.m = before.m;
  c.shear_bound = total * dth * before.fs +
                  1.25 * 0.5 * p.constants.shear_stiffness * d * total * dth * k_dot_n * k_perp + 1e-9 * before.fs;
  const double rolling_bound = total * dth * theta_e +
                               1.25 * 0.25 * std::abs(branch_a - branch_b) / rbar * k_perp * total * dth;
  c.moment_bound = p.constants.rolling_stiffness * rolling_bound + 1e-9 * before.m;
  c.torque_bound = std::max(branch_a, branch_b) * c.shear_bound + c.moment_bound;
  for (int k = 0; k < steps; ++k) p.rigid_rotation(centre, dth * axis);
  EXPECT_EQ(p.history.state, InteractionState::intact);
  const Snapshot now = snapshot(p);
  const Vec3 w = total * axis;
  c.fn_error = std::abs(now.fn - before.fn) / before.fn;
  c.shear_error = norm(now.shear - rotate(before.shear, w));
  c.moment_error = norm(now.moment - rotate(before.moment, w));
  c.torque_error =
      std::max(norm(now.torque_a - rotate(before.torque_a, w)), norm(now.torque_b - rotate(before.torque_b, w)));
  // Magnitudes: Fn, |Fs| and |M| unchanged within the same bounds.
  EXPECT_LT(std::abs(now.fs - before.fs), c.shear_bound);
  EXPECT_LT(std::abs(now.m - before.m), c.moment_bound);
  return c;
}

void expect_within_bounds(const RotationCheck& c) {
  EXPECT_LT(c.fn_error, 1e-8);  // D is kept to rounding by an exact rotation of both centres
  EXPECT_LT(c.shear_error, c.shear_bound) << "relative " << c.shear_error / c.fs;
  EXPECT_LT(c.moment_error, c.moment_bound) << "relative " << c.moment_error / c.m;
  EXPECT_LT(c.torque_error, c.torque_bound);
}

TEST(ObjectivityLaw, RigidRotationOfEqualSpheresInThePlaneOfTheNormal) {
  // Axis z (normal to n throughout) through a point off the pair, 1000 steps of 1e-4 rad = 0.1 rad.
  // Only the carry error is left: bounds 1e-5 of |Fs| and a few 1e-5 of |M|.
  const RotationCheck c = rigid_rotation_check(kRadius, kRadius, {0, 0, 1}, {3e-3, -2e-3, 1e-3}, 0.1, 1000);
  expect_within_bounds(c);
  EXPECT_LT(c.shear_bound, 1.1e-5 * c.fs);
  EXPECT_LT(c.moment_bound, 5e-5 * c.m);
}

TEST(ObjectivityLaw, RigidRotationOfUnequalSpheres) {
  // Unequal radii, in-plane axis and an oblique axis (rotating n and twisting about it).
  // Bounds at 1e-4 rad steps: in-plane 1e-5 |Fs| and ~5e-3 |M|; oblique ~1.4e-3 |Fs| and ~5e-3 |M|.
  const Vec3 oblique = Vec3{1, 2, 3} / std::sqrt(14.0);
  for (const Vec3& axis : {Vec3{0, 0, 1}, oblique}) {
    SCOPED_TRACE(::testing::Message() << "axis " << axis.x << " " << axis.y << " " << axis.z);
    const RotationCheck c = rigid_rotation_check(kRa, kRb, axis, {-4e-3, 5e-3, 2e-3}, 0.1, 1000);
    expect_within_bounds(c);
    EXPECT_LT(c.shear_bound, 2e-3 * c.fs);
    EXPECT_LT(c.moment_bound, 1e-2 * c.m);
    // First order: a 4 times smaller step gives about 4 times smaller errors, so the law is
    // objective in the limit (a non-objective term would leave an error that does not shrink).
    const RotationCheck f = rigid_rotation_check(kRa, kRb, axis, {-4e-3, 5e-3, 2e-3}, 0.1, 4000);
    expect_within_bounds(f);
    EXPECT_LT(f.shear_error, 0.3 * c.shear_error);
    EXPECT_LT(f.moment_error, 0.3 * c.moment_error);
  }
}

TEST(ObjectivityLaw, SwappingTheSpheresGivesEqualAndOppositeActions) {
  // The same motion evaluated as (a, b) and as (b, a): unequal radii, loaded path, then an oblique
  // rigid rotation. At every step the force on each sphere and each torque must be the same.
  PairDriver ab = cohesive_pair(kRa, kRb), ba = cohesive_pair(kRa, kRb);
  ba.swapped = true;
  auto check = [&](const char* phase, int k) {
    const double scale_f = norm(ab.force_on_b()) + 1e-30, scale_t = norm(ab.torque_on_a()) + 1e-30;
    EXPECT_NEAR(ba.actions.normal_force, ab.actions.normal_force, 1e-9 * scale_f) << phase << k;
    EXPECT_LT(relative_gap(ba.actions.force_b, -ab.actions.force_b, scale_f), 1e-9) << phase << k;
    EXPECT_LT(relative_gap(ba.actions.torque_a, ab.actions.torque_b, scale_t), 1e-9) << phase << k;
    EXPECT_LT(relative_gap(ba.actions.torque_b, ab.actions.torque_a, scale_t), 1e-9) << phase << k;
    EXPECT_LT(relative_gap(ba.actions.rolling_moment, -ab.actions.rolling_moment,
                           norm(ab.actions.rolling_moment) + 1e-30),
              1e-9)
        << phase << k;
    EXPECT_EQ(ba.history.state, ab.history.state);
  };
  const double de = ab.peak_opening();
  for (int k = 0; k < 50; ++k) {
    ab.step({-0.5 * de / 50, 0, 0});
    ba.step({-0.5 * de / 50, 0, 0});
    check("closure ", k);
  }
  for (int k = 0; k < 100; ++k) {
    const Vec3 du{0, 2e-7, 1e-7}, wa{0, 8e-6, -3e-6}, wb{1e-6, -2e-6, 5e-6};
    ab.step(du, wa, wb);
    ba.step(du, wa, wb);
    check("shear and rolling ", k);
  }
  EXPECT_GT(norm(ab.actions.rolling_moment), 0.1 * ab.constants.plastic_moment);
  for (int k = 0; k < 100; ++k) {
    const Vec3 w = 1e-4 * Vec3{1, 2, 3} / std::sqrt(14.0);
    ab.rigid_rotation({1e-3, 0, 0}, w);
    ba.rigid_rotation({1e-3, 0, 0}, w);
    check("rigid rotation ", k);
  }
}

}  // namespace
}  // namespace cdem::lawtest
