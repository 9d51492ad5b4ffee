// Contact law between never-linked spheres (docs/model.md 1.2 and 1.6): created when D <= Ra + Rb,
// no tension, deleted (state none) as soon as D > Ra + Rb, Coulomb friction with Phi_c and no
// failure. Phi_c = 20 deg and Phi_i = 30 deg, so that the cap shows which angle is used.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pair_driver.hpp"

namespace cdem::lawtest {
namespace {

PairDriver apart_pair(double gap) { return contact_pair(kRadius, 0.7 * kRadius, gap, distinct_friction_material()); }

double contact_radius_sum() { return 1.7 * kRadius; }

TEST(ContactLaw, ConstantsUseRaPlusRb) {
  const PairDriver p = apart_pair(1e-6);
  EXPECT_DOUBLE_EQ(p.constants.initial_distance, contact_radius_sum());
  const InteractionConstants c = interaction_constants(kRadius, 0.7 * kRadius, contact_radius_sum(), Material{});
  EXPECT_DOUBLE_EQ(p.constants.normal_stiffness, c.normal_stiffness);
  EXPECT_DOUBLE_EQ(p.constants.rolling_stiffness, c.rolling_stiffness);
}

TEST(ContactLaw, NothingWhileApart) {
  PairDriver p = apart_pair(1e-6);
  for (int k = 0; k < 9; ++k) {
    p.step({-1e-7, 1e-7, 0}, {0, 0, 1e-5}, {0, 1e-5, 0});  // approaching, still apart
    EXPECT_EQ(p.history.state, InteractionState::none) << k;
    EXPECT_EQ(norm(p.actions.force_b), 0.0);
    EXPECT_EQ(norm(p.actions.torque_a) + norm(p.actions.torque_b), 0.0);
  }
}

TEST(ContactLaw, CreationStepHasNoShearOrRollingIncrement) {
  PairDriver p = apart_pair(1e-7);
  // One step that closes the gap to an overlap of 2e-7 m while sliding and spinning both spheres.
  p.step({-3e-7, 2e-6, -1e-6}, {0, 0, 1e-4}, {0, 2e-4, 0});
  ASSERT_EQ(p.history.state, InteractionState::contact);
  const double overlap = contact_radius_sum() - p.distance();
  ASSERT_GT(overlap, 1e-7);
  EXPECT_NEAR(p.actions.normal_force, p.constants.normal_stiffness * overlap, 1e-9 * p.actions.normal_force);
  EXPECT_LT(norm(p.shear_on_b()), 1e-12 * p.actions.normal_force) << "the pair was apart at the start of the step";
  EXPECT_EQ(norm(p.actions.rolling_moment), 0.0);
  EXPECT_EQ(norm(p.history.shear_force), 0.0);
  EXPECT_EQ(norm(p.history.elastic_rolling_angle), 0.0);
  EXPECT_EQ(p.history.failure, FailureMode::none);
  // The next step accumulates: pure tangential slide by 1e-8 m gives |Fs| = Ks 1e-8.
  const Vec3 t = cross(p.normal(), {0, 0, 1});
  p.step(1e-8 * t);
  EXPECT_NEAR(norm(p.shear_on_b()), p.constants.shear_stiffness * 1e-8, 1e-6 * p.constants.shear_stiffness * 1e-8);
}

TEST(ContactLaw, NoTensionAndDeletedWhenApart) {
  PairDriver p = apart_pair(0);
  p.step({-1e-6, 0, 0});  // overlap 1 um: created
  ASSERT_EQ(p.history.state, InteractionState::contact);
  for (int k = 0; k < 5; ++k) p.step({0, 1e-8, 0}, {0, 0, 1e-6}, {});  // some shear and rolling
  ASSERT_GT(norm(p.history.shear_force), 0.0);
  ASSERT_GT(norm(p.history.elastic_rolling_angle), 0.0);
  bool deleted = false;
  for (int k = 0; k < 30; ++k) {
    p.step({1e-7, 0, 0});  // separating, 0.1 um per step
    const double overlap = contact_radius_sum() - p.distance();
    EXPECT_GE(p.actions.normal_force, 0.0) << "a contact carries no tension, step " << k;
    if (overlap > 0) {
      EXPECT_EQ(p.history.state, InteractionState::contact);
      EXPECT_NEAR(p.actions.normal_force, p.constants.normal_stiffness * overlap,
                  1e-9 * p.constants.normal_stiffness * 1e-6);
    } else {
      deleted = true;
      EXPECT_EQ(p.history.state, InteractionState::none) << "deleted as soon as D > Ra + Rb";
      EXPECT_EQ(norm(p.actions.force_b), 0.0);
      EXPECT_EQ(norm(p.actions.torque_a) + norm(p.actions.torque_b), 0.0);
      EXPECT_EQ(norm(p.history.shear_force) + norm(p.history.elastic_rolling_angle), 0.0);
    }
  }
  EXPECT_TRUE(deleted);
  // A new contact starts from scratch.
  p.step({-4e-6, 0, 0});
  EXPECT_EQ(p.history.state, InteractionState::contact);
  EXPECT_EQ(norm(p.history.shear_force), 0.0);
  EXPECT_LT(norm(p.shear_on_b()), 1e-12 * p.actions.normal_force);
}

TEST(ContactLaw, CoulombCapWithPhiCAndNoFailure) {
  PairDriver p = apart_pair(0);
  p.step({-2e-6, 0, 0});  // overlap 2 um, held
  const double fn = p.actions.normal_force;
  const double cap = fn * std::tan(20 * std::numbers::pi / 180);
  const double ks = p.constants.shear_stiffness, d = p.distance();
  const double dphi = cap / (ks * d) / 500;  // the cap is reached after 500 elastic steps
  bool capped = false;
  for (int k = 1; k <= 2000; ++k) {
    p.orbit_b(dphi);
    const double fs = norm(p.shear_on_b());
    // The orbit keeps D to rounding (~1e-16 m after many steps: 1e-10 of the overlap), and the cap
    // follows the current Fn.
    EXPECT_NEAR(p.actions.normal_force, fn, 1e-9 * fn);
    const double cap_now = p.actions.normal_force * std::tan(20 * std::numbers::pi / 180);
    EXPECT_LE(fs, cap_now * (1 + 1e-12)) << "|Fs| <= Fn tan(Phi_c), step " << k;
    if (k < 499) {
      EXPECT_NEAR(fs, ks * d * dphi * k, 1e-6 * fs) << "elastic slope Ks before sliding";
    }
    if (k > 501) {
      EXPECT_NEAR(fs, cap_now, 1e-12 * cap) << "radial return onto the cap, step " << k;
      capped = true;
    }
    EXPECT_FALSE(p.actions.broke_now);
    EXPECT_EQ(p.history.state, InteractionState::contact);
    EXPECT_EQ(p.history.failure, FailureMode::none);
  }
  EXPECT_TRUE(capped);
}

}  // namespace
}  // namespace cdem::lawtest
