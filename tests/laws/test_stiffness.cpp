// Interaction constants (docs/model.md 1.3 and 1.7, Eqs. 2 and 10-12) and the per-material settings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/lanes.hpp"
#include "laws/cohesive_mtl_model.hpp"
#include "pair_driver.hpp"

namespace cdem::lawtest {
namespace {

constexpr double kPi = std::numbers::pi;

struct Geometry {
  double ra, rb, d;
};
constexpr Geometry kGeometries[] = {{6e-3, 6e-3, 12.2e-3}, {6e-3, 3e-3, 9.1e-3}, {2e-3, 5e-3, 7.5e-3}};

TEST(StiffnessEq2, NormalAndShearStiffnessAndAreaFollowEq2) {
  const Material m;  // C50 with the MTL coefficients alpha 4.4, beta 3.34, gamma 4.57
  const double e = m.young_modulus, nu = m.poisson_ratio;
  for (const Geometry& g : kGeometries) {
    const InteractionConstants c = interaction_constants(g.ra, g.rb, g.d, m);
    const double r = std::min(g.ra, g.rb), sint = kPi * r * r;
    const double kn = e * sint / g.d * (1 + 4.4) / (3.34 * (1 + nu) + 4.57 * (1 - 4.4 * nu));
    EXPECT_NEAR(c.interaction_area, sint, 1e-12 * sint);
    EXPECT_NEAR(c.normal_stiffness, kn, 1e-12 * kn);
    EXPECT_NEAR(c.shear_stiffness, kn * (1 - 4.4 * nu) / (1 + nu), 1e-12 * kn);
    EXPECT_EQ(c.initial_distance, g.d);
  }
  // Kn and Kr scale with 1/D_init; Sint and Mplas do not depend on it.
  const InteractionConstants near = interaction_constants(5e-3, 4e-3, 9e-3, m);
  const InteractionConstants far = interaction_constants(5e-3, 4e-3, 18e-3, m);
  EXPECT_NEAR(far.normal_stiffness, 0.5 * near.normal_stiffness, 1e-12 * near.normal_stiffness);
  EXPECT_NEAR(far.rolling_stiffness, 0.5 * near.rolling_stiffness, 1e-12 * near.rolling_stiffness);
  EXPECT_DOUBLE_EQ(far.plastic_moment, near.plastic_moment);
  EXPECT_DOUBLE_EQ(far.interaction_area, near.interaction_area);
}

TEST(StiffnessEq2, StructuralCheckRecoversNuAndE) {
  // With kappa = Ks/Kn, Eq. 2 is nu = (1 - kappa)/(alpha + kappa), E = (Kn D/Sint)(beta + gamma kappa)/(alpha + kappa).
  for (bool mtl : {true, false}) {
    for (double nu : {0.0, 0.05, 0.12, 0.16, 0.2, 0.22}) {
      Material m;
      m.micro_macro = paper_micro_macro(mtl);
      m.poisson_ratio = nu;
      m.young_modulus = 26e9;
      const MicroMacro& mm = m.micro_macro;
      const InteractionConstants c = interaction_constants(4e-3, 5e-3, 9.3e-3, m);
      const double kappa = c.shear_stiffness / c.normal_stiffness;
      SCOPED_TRACE(::testing::Message() << "mtl " << mtl << " nu " << nu);
      EXPECT_NEAR((1 - kappa) / (mm.alpha + kappa), nu, 1e-12);
      EXPECT_NEAR(poisson_ratio_from_stiffness_ratio(mm, kappa), nu, 1e-12);
      EXPECT_NEAR(shear_to_normal_ratio(mm, nu), kappa, 1e-12);
      const double e_back =
          c.normal_stiffness * 9.3e-3 / c.interaction_area * (mm.beta + mm.gamma * kappa) / (mm.alpha + kappa);
      EXPECT_NEAR(e_back, 26e9, 1e-12 * 26e9);
    }
  }
  // The paper's two coefficient sets (Eq. 4 and the Table 4 caption).
  EXPECT_EQ(paper_micro_macro(false).alpha, 4.24);
  EXPECT_EQ(paper_micro_macro(false).beta, 3.4524);
  EXPECT_EQ(paper_micro_macro(false).gamma, 5.04);
  EXPECT_EQ(paper_micro_macro(true).alpha, 4.4);
  EXPECT_EQ(paper_micro_macro(true).beta, 3.34);
  EXPECT_EQ(paper_micro_macro(true).gamma, 4.57);
}

TEST(StiffnessEq2, ShearStiffnessVanishesAtNuOneOverAlpha) {
  const MicroMacro mm = paper_micro_macro(true);
  EXPECT_NEAR(shear_to_normal_ratio(mm, 1 / mm.alpha), 0.0, 1e-15);
  EXPECT_GT(shear_to_normal_ratio(mm, 0.99 / mm.alpha), 0.0);
  EXPECT_LT(shear_to_normal_ratio(mm, 1.01 / mm.alpha), 0.0);
  EXPECT_NEAR(shear_to_normal_ratio(mm, 0.0), 1.0, 1e-15);  // nu = 0: Ks = Kn
}

TEST(StiffnessEq2, RollingStiffnessAndPlasticMomentFollowEqs11And12) {
  Material m;
  m.mtl.beta_r = 7;
  m.mtl.eta = 3;
  for (const Geometry& g : kGeometries) {
    const InteractionConstants c = interaction_constants(g.ra, g.rb, g.d, m);
    const double r = std::min(g.ra, g.rb), inertia = kPi * std::pow(r, 4) / 4;
    EXPECT_NEAR(c.rolling_stiffness, 7 * m.young_modulus * inertia / g.d, 1e-12 * c.rolling_stiffness);
    EXPECT_NEAR(c.plastic_moment, 3 * m.tension_cutoff * kPi * std::pow(r, 3) / 4, 1e-12 * c.plastic_moment);
    EXPECT_NEAR(c.plastic_moment, 3 * m.tension_cutoff * inertia / r, 1e-12 * c.plastic_moment);
  }
}

TEST(StiffnessEq2, OrdersOfMagnitudeOfModelSection18) {
  // docs/model.md 1.8 quotes, for C50 with the MTL and "equal 6 mm spheres": Kn ~ 3.2e8 N/m,
  // Ks/Kn = 0.10, Kr ~ 1.2e4 N.m/rad, Mplas ~ 3.1 N.m, yield angle ~ 2.6e-4 rad, delta_e ~ 1.3 um,
  // delta_max ~ 18 um. Findings:
  //  * "6 mm" is the RADIUS. A 6 mm diameter (R = 3 mm) gives Kn 1.7e8, Kr 1.6e3 and Mplas 0.39.
  //  * At D = 2R = 12 mm, Eqs. 2, 11, 12 give Kn 3.35e8, Ks/Kn 0.100, Kr 1.27e4, Mplas 3.10,
  //    delta_e 1.23 um, delta_max 17.2 um, Mplas/Kr 2.43e-4: each within 8 % of the quotes.
  //  * The quoted Kn, Kr, delta_e and delta_max all match D ~ 12.57 mm (a 0.57 mm packing gap,
  //    D/2R = 1.047) to 1-3 %; the quoted yield angle is the ratio of the rounded 3.1 / 1.2e4.
  const Material m;
  const auto check = [&](double d, double tol) {
    const InteractionConstants c = interaction_constants(6e-3, 6e-3, d, m);
    const double de = m.tension_cutoff * c.interaction_area / c.normal_stiffness;
    SCOPED_TRACE(::testing::Message() << "D = " << d);
    EXPECT_NEAR(c.normal_stiffness, 3.2e8, tol * 3.2e8);
    EXPECT_NEAR(c.shear_stiffness / c.normal_stiffness, 0.10, 1e-12);
    EXPECT_NEAR(c.rolling_stiffness, 1.2e4, tol * 1.2e4);
    EXPECT_NEAR(c.plastic_moment, 3.1, 0.01 * 3.1);  // independent of D
    EXPECT_NEAR(de, 1.3e-6, tol * 1.3e-6);
    EXPECT_NEAR((1 + m.softening) * de, 18e-6, tol * 18e-6);
    EXPECT_NEAR(de / d, 1.0e-4, tol * 1.0e-4);
    return c;
  };
  const InteractionConstants touching = check(12e-3, 0.08);
  EXPECT_NEAR(touching.normal_stiffness, 3.352e8, 1e-3 * 3.352e8);
  EXPECT_NEAR(touching.rolling_stiffness, 1.272e4, 1e-3 * 1.272e4);
  EXPECT_NEAR(touching.plastic_moment / touching.rolling_stiffness, 2.43e-4, 0.01 * 2.43e-4);
  check(12.57e-3, 0.03);
  // The diameter reading is off by a factor of 2 to 8, not a rounding.
  const InteractionConstants small = interaction_constants(3e-3, 3e-3, 6e-3, m);
  EXPECT_LT(small.normal_stiffness, 0.6 * 3.2e8);
  EXPECT_LT(small.rolling_stiffness, 0.2 * 1.2e4);
}

// The identification runs of Fig. 8 bypass Eq. 2: Kn = E Sint / D_init, Ks = kappa Kn, whatever nu,
// alpha, beta and gamma say; the MTL constants stay those of Eqs. 11-12.
TEST(StiffnessEq2, StiffnessRatioGivesTheIdentificationStiffnesses) {
  Material m;
  m.poisson_ratio = 0.1;
  const InteractionConstants eq2 = interaction_constants(6e-3, 4e-3, 10.5e-3, m);
  for (double kappa : {0.0, 0.25, 1.0}) {
    m.stiffness_ratio = kappa;
    const InteractionConstants c = interaction_constants(6e-3, 4e-3, 10.5e-3, m);
    EXPECT_DOUBLE_EQ(c.normal_stiffness, 30e9 * kPi * 4e-3 * 4e-3 / 10.5e-3);
    EXPECT_DOUBLE_EQ(c.shear_stiffness, kappa * c.normal_stiffness);
    EXPECT_EQ(c.rolling_stiffness, eq2.rolling_stiffness);
    EXPECT_EQ(c.plastic_moment, eq2.plastic_moment);
  }
}

TEST(StiffnessEq2, LawSettingsCarryTheMaterial) {
  Material m;
  m.friction_angle_cohesive = 35;
  m.friction_angle_contact = 25;
  m.mtl.frame = RollingFrame::paper_literal;
  LawSettings s = law_settings(m);
  EXPECT_NEAR(s.tan_friction_cohesive, std::tan(35 * kPi / 180), 1e-15);
  EXPECT_NEAR(s.tan_friction_contact, std::tan(25 * kPi / 180), 1e-15);
  EXPECT_EQ(s.tension_cutoff, 3.65e6);
  EXPECT_EQ(s.cohesion, 14e6);
  EXPECT_EQ(s.softening, 13);
  EXPECT_TRUE(s.mtl_enabled);
  EXPECT_FALSE(s.carry_rolling_frame);
  m.mtl.enabled = false;
  m.mtl.frame = RollingFrame::carried;
  s = law_settings(m);
  EXPECT_FALSE(s.mtl_enabled);
  EXPECT_TRUE(s.carry_rolling_frame);
}

// The solver recomputes the constants at every evaluation, eight links at once or one at a time:
// both must give the bits of the one formula, and the link keeps nothing else than D_init.
TEST(StiffnessEq2, EightAtOnceGiveTheBitsOfOne) {
  static_assert(constant_rows<CohesiveMtlModel>().values == 1, "a link keeps D_init alone");
  Material m;
  m.poisson_ratio = 0.17;
  const StiffnessRule rule = law_settings(m).stiffness;
  const auto ra = [](int i) { return 3e-3 + 4.1e-4 * i; };
  const auto rb = [](int i) { return 6e-3 - 3.7e-4 * i; };  // crosses ra: min takes either side
  const auto d = [&](int i) { return (ra(i) + rb(i)) * (1 + 0.013 * i); };
  const InteractionConstantsOf<Lanes> eight =
      interaction_constants<Lanes>(lanes_of(ra), lanes_of(rb), lanes_of(d), rule);
  for (int i = 0; i < kLanes; ++i) {
    const InteractionConstants one = CohesiveMtlModel::constants(CohesiveMtlModel::link_stored(ra(i), rb(i), d(i)),
                                                                 ra(i), rb(i), law_settings(m));
    const InteractionConstants from_material = interaction_constants(ra(i), rb(i), d(i), m);
    for (const InteractionConstants* c : {&one, &from_material}) {
      EXPECT_EQ(eight.normal_stiffness[i], c->normal_stiffness) << "lane " << i;
      EXPECT_EQ(eight.shear_stiffness[i], c->shear_stiffness) << "lane " << i;
      EXPECT_EQ(eight.rolling_stiffness[i], c->rolling_stiffness) << "lane " << i;
      EXPECT_EQ(eight.plastic_moment[i], c->plastic_moment) << "lane " << i;
      EXPECT_EQ(eight.interaction_area[i], c->interaction_area) << "lane " << i;
      EXPECT_EQ(eight.initial_distance[i], c->initial_distance) << "lane " << i;
    }
  }
}

}  // namespace
}  // namespace cdem::lawtest
