// Shear law and Mohr-Coulomb failure of a cohesive link (docs/model.md 1.5). The link is first brought
// to a held opening or closure (fixed Fn, including tension), then b slides around a on a circle
// of radius D, so the distance and Fn stay fixed while the tangential displacement grows by
// D dphi per step. Phi_c (20 deg) differs from Phi_i (30 deg) so that the two cannot be confused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pair_driver.hpp"

namespace cdem::lawtest {
namespace {

// A C50 link held at opening delta0 (reached in 20 radial steps).
PairDriver held_link(double delta0) {
  PairDriver p = cohesive_pair(kRadius, kRadius, kGap, distinct_friction_material());
  for (int k = 0; k < 20; ++k) p.step({delta0 / 20, 0, 0});
  return p;
}

struct SlideOutcome {
  int break_step = -1;
  double last_intact_shear = 0;  // |Fs| on the last step the link survived
  double normal_force = 0;       // the held Fn
  double shear_step = 0;         // Ks D dphi: elastic increment of |Fs| per step
};

// Slides a held link until it breaks: each surviving step must be elastic (|Fs| = Ks s, Fs
// against the motion, Fn unchanged, f1 <= 0).
SlideOutcome slide_to_failure(PairDriver& p, double steps_to_threshold) {
  SlideOutcome out;
  out.normal_force = p.actions.normal_force;
  const double ks = p.constants.shear_stiffness, distance = p.distance();
  const double threshold =
      out.normal_force * p.settings.tan_friction_cohesive + p.constants.interaction_area * p.settings.cohesion;
  const double dphi = threshold / (ks * distance) / steps_to_threshold;
  out.shear_step = ks * distance * dphi;
  for (int k = 1; k <= 2 * steps_to_threshold; ++k) {
    const PairActions a = p.orbit_b(dphi);
    if (a.broke_now) {
      out.break_step = k;
      return out;
    }
    const Vec3 fs = p.shear_on_b();
    const double s = distance * dphi * k;  // arc length slid (its chord projections add up to it to O(dphi^2))
    EXPECT_NEAR(norm(fs), ks * s, 1e-6 * ks * s) << "elastic slope Ks, step " << k;
    EXPECT_NEAR(norm(p.history.shear_force - fs), 0.0, 1e-9 * norm(fs)) << "stored Fs is the applied one";
    EXPECT_NEAR(dot(p.history.shear_force, p.normal()), 0.0, 1e-12 * norm(fs)) << "Fs left the tangent plane";
    const double phi = dphi * k;
    const Vec3 motion{-std::sin(phi), std::cos(phi), 0};
    EXPECT_LT(dot(fs, motion), -(1 - 1e-9) * norm(fs)) << "Fs on b must oppose b's sliding";
    // The orbit keeps D to rounding, ~1e-16 m after thousands of steps: 1e-9 of the peak tension.
    EXPECT_NEAR(a.normal_force, out.normal_force, 1e-9 * p.peak_tension());
    EXPECT_LE(norm(fs) - a.normal_force * p.settings.tan_friction_cohesive -
                  p.constants.interaction_area * p.settings.cohesion,
              0.0)
        << "a surviving link must satisfy f1 <= 0";
    EXPECT_NE(p.history.state, InteractionState::broken);
    EXPECT_EQ(norm(a.rolling_moment), 0.0) << "equal radii, no spin: sliding is not rolling";
    out.last_intact_shear = norm(fs);
  }
  return out;
}

// Slides a link that already carries shear and rolling until it breaks; returns the break step.
int slide_to_failure_after_rolling(PairDriver& p) {
  for (int k = 1; k <= 100000; ++k) {
    if (p.orbit_b(1e-6).broke_now) return k;
  }
  return -1;
}

TEST(ShearLaw, MohrCoulombThresholdUnderHeldCompressionAndTension) {
  const PairDriver probe = held_link(0);
  const double de = probe.peak_opening();
  const double sint_c0 = probe.constants.interaction_area * probe.settings.cohesion;
  const double tan_i = std::tan(30 * std::numbers::pi / 180);
  // Closures and openings; the last two are in tension (Fn < 0, below the peak T Sint).
  for (double delta0 : {-2 * de, -0.5 * de, 0.0, 0.5 * de, 0.9 * de}) {
    SCOPED_TRACE(::testing::Message() << "delta0 / delta_e = " << delta0 / de);
    PairDriver p = held_link(delta0);
    const double kn = p.constants.normal_stiffness;
    ASSERT_NEAR(p.actions.normal_force, -kn * delta0, 1e-9 * kn * de);
    const SlideOutcome r = slide_to_failure(p, 2000);
    ASSERT_GT(r.break_step, 0) << "never broke in shear";
    const double threshold = r.normal_force * tan_i + sint_c0;  // |Fs| = Fn tan(Phi_i) + Sint C0
    // It survived every step up to one increment below the threshold and broke on the step whose
    // elastic trial crossed it.
    EXPECT_LE(r.last_intact_shear, threshold * (1 + 1e-9));
    EXPECT_GT(r.last_intact_shear + r.shear_step, threshold * (1 - 1e-9));
    EXPECT_NEAR(r.break_step, 2000, 1);
    EXPECT_TRUE(p.actions.broke_now);
    EXPECT_EQ(p.history.state, InteractionState::broken);
    EXPECT_EQ(p.history.failure, FailureMode::shear);
  }
}

TEST(ShearLaw, TensionLowersTheShearStrength) {
  // Same slide increment for all: the break comes later the more the link is compressed.
  const double de = held_link(0).peak_opening();
  int previous = 1 << 30;
  for (double delta0 : {-1.0 * de, 0.0, 0.8 * de}) {
    PairDriver p = held_link(delta0);
    const double dphi = 1e-6;
    int k = 1;
    while (!p.orbit_b(dphi).broke_now && k < 100000) ++k;
    EXPECT_LT(k, previous) << "delta0 / delta_e = " << delta0 / de;
    previous = k;
  }
}

TEST(ShearLaw, BrokenLinkSlidesAtCoulombWithPhiCUnderCompression) {
  PairDriver p = held_link(-2 * held_link(0).peak_opening());
  const double fn = p.actions.normal_force;
  ASSERT_GT(fn, 0.0);
  const SlideOutcome r = slide_to_failure(p, 1000);
  ASSERT_GT(r.break_step, 0);
  const double tan_c = std::tan(20 * std::numbers::pi / 180);
  // The break keeps Fn (compression about D_init) and returns Fs radially to Fn tan(Phi_c).
  EXPECT_NEAR(p.actions.normal_force, fn, 1e-9 * fn) << "Fn must be continuous at a shear break";
  EXPECT_NEAR(norm(p.shear_on_b()), p.actions.normal_force * tan_c, 1e-12 * fn);
  for (int k = 0; k < 500; ++k) {
    p.orbit_b(r.shear_step / (p.constants.shear_stiffness * p.distance()));
    EXPECT_NEAR(p.actions.normal_force, fn, 1e-9 * fn);
    EXPECT_NEAR(norm(p.shear_on_b()), p.actions.normal_force * tan_c, 1e-12 * fn) << "sliding step " << k;
    EXPECT_FALSE(p.actions.broke_now);
    EXPECT_EQ(p.history.state, InteractionState::broken);
  }
  // Reversing the slide unloads elastically with Ks from the cap (it does not stay on the cap).
  const double before = norm(p.shear_on_b());
  p.orbit_b(-r.shear_step / (p.constants.shear_stiffness * p.distance()));
  EXPECT_NEAR(before - norm(p.shear_on_b()), r.shear_step, 1e-6 * r.shear_step);
  // Opening the crack (radially, past D_init): no force, no torque, and no friction remembered.
  const Vec3 n = p.normal();
  p.step(3 * p.peak_opening() * n);
  EXPECT_EQ(norm(p.actions.force_b), 0.0);
  EXPECT_EQ(norm(p.actions.torque_a) + norm(p.actions.torque_b), 0.0);
  EXPECT_EQ(norm(p.history.shear_force), 0.0);
  // Closing it again radially: compression about D_init, and a fresh (zero) shear force.
  p.step(-4 * p.peak_opening() * n);
  EXPECT_NEAR(p.actions.normal_force, p.constants.normal_stiffness * -p.opening(), 1e-9 * fn);
  EXPECT_GT(p.actions.normal_force, 0.0);
  EXPECT_LT(norm(p.shear_on_b()), 1e-9 * fn);
}

TEST(ShearLaw, ShearBreakResetsTheMtl) {
  // docs/model.md 1.5: the broken link keeps the MTL while Fn > 0, "with its state reset at the break".
  PairDriver p = held_link(-2 * held_link(0).peak_opening());
  const double kr = p.constants.rolling_stiffness, theta = 0.5 * p.yield_rolling_angle();
  p.step({}, {0, 0, 2 * theta}, {});  // elastic rolling theta_r = theta about z
  ASSERT_NEAR(norm(p.moment_on_b()), kr * theta, 1e-9 * kr * theta);
  ASSERT_GT(slide_to_failure_after_rolling(p), 0);
  EXPECT_EQ(p.history.failure, FailureMode::shear);
  EXPECT_EQ(norm(p.actions.rolling_moment), 0.0);
  EXPECT_EQ(norm(p.history.elastic_rolling_angle), 0.0);
  p.step({}, {0, 0, 1e-6}, {});  // new rolling counts from zero: Kr * 5e-7
  EXPECT_NEAR(norm(p.moment_on_b()), kr * 5e-7, 1e-6 * kr * 5e-7);
}

TEST(ShearLaw, BrokenLinkInTensionCarriesNothing) {
  PairDriver p = held_link(0.5 * held_link(0).peak_opening());
  ASSERT_GT(slide_to_failure(p, 1000).break_step, 0);
  EXPECT_EQ(p.actions.normal_force, 0.0);
  EXPECT_EQ(norm(p.actions.force_b), 0.0);
  for (int k = 0; k < 50; ++k) {
    p.orbit_b(1e-5);
    EXPECT_EQ(norm(p.actions.force_b), 0.0);
    EXPECT_EQ(norm(p.actions.torque_a), 0.0);
  }
}

TEST(ShearLaw, SpinOfEitherSphereShearsTheContactPoint) {
  // n = +x. A spinning by +theta about z moves a's contact point by +ra theta along y, so the
  // relative displacement of b is -ra theta y and Fs on b = +Ks ra theta y; b spinning by +theta
  // moves b's contact point by -rb theta y: the same Fs. ra = rb = D/2 (half-gap rule, docs/model.md 1.1).
  PairDriver p = cohesive_pair(kRadius, kRadius);
  const double ks = p.constants.shear_stiffness, half = 0.5 * p.distance(), theta = 1e-6;
  p.step({}, {0, 0, theta}, {});
  EXPECT_NEAR(relative_gap(p.shear_on_b(), {0, ks * half * theta, 0}, ks * half * theta), 0.0, 1e-9);
  p.step({}, {}, {0, 0, theta});
  EXPECT_NEAR(relative_gap(p.shear_on_b(), {0, 2 * ks * half * theta, 0}, ks * half * theta), 0.0, 1e-9);
  // Force torques: ra n x (-F) on a and (-rb n) x F on b, both -Ks ra rb ... about z.
  const double fs = 2 * ks * half * theta;
  EXPECT_NEAR(p.torque_on_a().z - (-p.moment_on_b().z), -half * fs, 1e-9 * half * fs);
  EXPECT_NEAR(p.torque_on_b().z - p.moment_on_b().z, -half * fs, 1e-9 * half * fs);
}

}  // namespace
}  // namespace cdem::lawtest
