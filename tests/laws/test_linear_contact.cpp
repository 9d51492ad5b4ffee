// The textbook linear contact with Coulomb friction (laws/linear_contact_model.hpp), on two spheres
// driven kinematically, without the solver: Fn = Kn overlap, Fs elastic with Ks until it reaches
// Fn tan(Phi_c), then sliding at that cap; nothing while apart, and a fresh contact on each touch.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laws/linear_contact_model.hpp"

namespace cdem {
namespace {

using Model = LinearContactModel;
constexpr double ra = 6e-3, rb = 4e-3;

struct Pair {
  explicit Pair(const Material& m = {}) : material(m) {}
  Material material;
  Model::Constants c = Model::contact_constants(ra, rb, material);
  Model::Settings s = Model::settings(material);
  Model::History h;
  Vec3 position_b{ra + rb + 1e-6, 0, 0};  // 1 um apart
  PairActions act;
  double work = 0;  // done on b by the driver against the contact (trapezoid rule)

  const PairActions& move_b(const Vec3& du) {
    const Vec3 before = act.force_b;
    position_b += du;
    PairKinematics k;
    k.position_b = position_b;
    k.radius_a = ra;
    k.radius_b = rb;
    k.velocity_b = du / 1e-6;
    k.dt = 1e-6;
    act = Model::evaluate(k, c, s, h);
    work -= 0.5 * dot(before + act.force_b, du);
    return act;
  }
  // b slides on the circle about a (at the origin) through the angle dphi: D, hence Fn, stays.
  const PairActions& slide_b(double dphi) {
    const double d = norm(position_b), phi = std::atan2(position_b.y, position_b.x) + dphi;
    return move_b(Vec3{d * std::cos(phi), d * std::sin(phi), 0} - position_b);
  }
};

// Eq. 2 at D = Ra + Rb: Kn = (E Sint / D) (1 + alpha) / (beta (1 + nu) + gamma (1 - alpha nu)).
TEST(LinearContact, StiffnessesAreEq2AtTheContactDistance) {
  const Material m;
  const Model::Constants c = Model::contact_constants(ra, rb, m);
  const double sint = std::numbers::pi * rb * rb, nu = m.poisson_ratio;
  const MicroMacro& mm = m.micro_macro;
  const double kn = m.young_modulus * sint / (ra + rb) * (1 + mm.alpha) / (mm.beta * (1 + nu) + mm.gamma * (1 - mm.alpha * nu));
  EXPECT_NEAR(c.normal_stiffness, kn, 1e-12 * kn);
  EXPECT_NEAR(c.shear_stiffness, kn * (1 - mm.alpha * nu) / (1 + nu), 1e-12 * kn);
  EXPECT_EQ(c.contact_distance, ra + rb);
  // A link of the assembly is a contact like any other: its stress-free distance is ignored.
  const Model::Constants link = Model::link_constants(ra, rb, 1.2 * (ra + rb), m);
  EXPECT_EQ(link.normal_stiffness, c.normal_stiffness);
  EXPECT_EQ(link.contact_distance, ra + rb);
}

TEST(LinearContact, ApartSpheresFeelNothing) {
  Pair p;
  p.move_b({-0.5e-6, 0, 0});
  EXPECT_EQ(p.h.state, Model::State::apart);
  EXPECT_EQ(norm(p.act.force_b), 0.0);
  EXPECT_EQ(Model::state_names[Model::state(p.h)], "none");
}

TEST(LinearContact, NormalForceIsKnTimesTheOverlapBothWays) {
  Pair p;
  for (int i = 0; i < 30; ++i) p.move_b({-0.1e-6, 0, 0});  // 2 um overlap
  const double overlap = ra + rb - p.position_b.x;
  ASSERT_GT(overlap, 1.9e-6);
  EXPECT_EQ(p.h.state, Model::State::contact);
  EXPECT_NEAR(p.act.normal_force, p.c.normal_stiffness * overlap, 1e-9 * p.act.normal_force);
  EXPECT_NEAR(p.act.force_b.x, p.c.normal_stiffness * overlap, 1e-9 * p.act.normal_force);  // pushes b along +x
  // Elastic: the work done compressing is 1/2 Kn overlap^2, the energy the model reports, and
  // unloading gives it all back.
  const double spring = 0.5 * p.c.normal_stiffness * overlap * overlap;
  EXPECT_NEAR(Model::elastic_energy(Vec3{p.position_b.x, 0, 0}, p.c, p.s, p.h), spring, 1e-9 * spring);
  EXPECT_NEAR(p.work, spring, 1e-3 * spring);  // the trapezoid rule on a linear force is exact but
                                               // for the step that entered contact
  for (int i = 0; i < 30; ++i) p.move_b({0.1e-6, 0, 0});
  EXPECT_EQ(p.h.state, Model::State::apart);
  EXPECT_NEAR(p.work, 0.0, 1e-3 * spring);
}

TEST(LinearContact, ShearIsElasticUntilCoulombThenSlides) {
  Material m;
  m.friction_angle_contact = 25;
  Pair p(m);
  for (int i = 0; i < 30; ++i) p.move_b({-0.1e-6, 0, 0});
  const double fn = p.act.normal_force, cap = fn * std::tan(25 * std::numbers::pi / 180);
  const double slip = cap / p.c.shear_stiffness;  // the tangential travel at which it slides
  const double d = norm(p.position_b), dphi = slip / 50 / d;
  double travel = 0;
  while (travel + d * dphi < 0.98 * slip) {
    p.slide_b(dphi);
    travel += d * dphi;
    EXPECT_NEAR(norm(p.act.shear_force), p.c.shear_stiffness * travel, 1e-3 * cap) << travel / slip;
    EXPECT_LT(dot(p.act.shear_force, Vec3{0, 1, 0}), 0.0);  // it resists b's motion along +y
  }
  for (int i = 0; i < 100; ++i) p.slide_b(dphi);
  EXPECT_NEAR(norm(p.act.shear_force), cap, 1e-6 * cap);
  EXPECT_NEAR(p.act.normal_force, fn, 1e-6 * fn);
  // Reversing the slide unloads elastically: |Fs| drops by Ks D dphi a step.
  const double before = norm(p.act.shear_force);
  p.slide_b(-dphi);
  EXPECT_NEAR(before - norm(p.act.shear_force), p.c.shear_stiffness * d * dphi, 1e-2 * p.c.shear_stiffness * d * dphi);
}

TEST(LinearContact, EachTouchStartsWithoutShear) {
  Pair p;
  p.move_b({-2e-6, 1e-6, 0});  // touches in this step while also moving tangentially
  EXPECT_EQ(p.h.state, Model::State::contact);
  EXPECT_EQ(norm(p.act.shear_force), 0.0);
  p.move_b({0, 1e-6, 0});
  EXPECT_GT(norm(p.act.shear_force), 0.0);
  p.move_b({5e-6, 0, 0});  // apart: the history goes
  EXPECT_EQ(p.h.state, Model::State::apart);
  EXPECT_EQ(norm(p.h.shear_force), 0.0);
  p.move_b({-5e-6, 1e-6, 0});
  EXPECT_EQ(norm(p.act.shear_force), 0.0);
}

TEST(LinearContact, ActionsBalanceAboutTheContactPoint) {
  Pair p;
  p.move_b({-2e-6, 0, 0});
  p.move_b({0, 1e-6, 0.5e-6});
  // Torques come from Fs at the contact point only: tau_a + tau_b + (x_b - x_a) x F_b = 0 when F
  // acts at one point between the centres (angular momentum balance of the pair).
  const Vec3 balance = p.act.torque_a + p.act.torque_b + cross(p.position_b, p.act.force_b);
  EXPECT_LT(norm(balance), 1e-12 * norm(p.act.force_b) * ra);
  EXPECT_EQ(norm(p.act.rolling_moment), 0.0);
}

}  // namespace
}  // namespace cdem
