// Softening regularised by fracture energy (docs/model.md 1.4, laws/softening.hpp): two links of
// different size, each opened to rupture, dissipate the same energy per unit area when the law is
// regularised, and energies in the ratio of their lengths when it is the paper's. The energy is
// the work the driver does (trapezoid rule on the law's own forces), checked against the analytic
// triangle T^2 (1 + zeta) l_ref / (2 E_n) and against the law's own dissipation bookkeeping.
#include <gtest/gtest.h>

#include <cmath>

#include "pair_driver.hpp"

namespace cdem::lawtest {
namespace {

Material regularised(double reference_length) {
  Material m;
  m.softening_regularisation = SofteningRegularisation::fracture_energy;
  m.softening_reference_length = reference_length;
  return m;
}

// Opens the link in small steps until it breaks in tension; returns the work per unit area (J/m^2)
// and the law's dissipated energy per unit area just before the break.
struct Rupture {
  double work_per_area = 0, dissipated_per_area = 0, broke_at_opening = 0;
  bool broke = false;
};
Rupture open_to_rupture(PairDriver p) {
  Rupture r;
  const double step = p.peak_opening() / 200;
  for (int k = 0; k < 200000 && !r.broke; ++k) {
    const double before = normal_dissipated_energy(p.constants, p.settings, p.history);
    const PairActions& a = p.step({step, 0, 0});
    if (a.broke_now) {
      r.broke = true;
      r.broke_at_opening = p.opening();
      r.dissipated_per_area = before / p.constants.interaction_area;
    }
  }
  r.work_per_area = p.work / p.constants.interaction_area;
  return r;
}

// g = T^2 (1 + zeta) l_ref / (2 E_n): the triangle T Sint x delta_max / 2 over Sint, with
// Kn = E_n Sint / D_init and (1 + zeta_link) D_init = (1 + zeta) l_ref.
double analytic_energy_per_area(const Material& m) {
  const double en = stiffness_rule(m).normal_modulus;
  return m.tension_cutoff * m.tension_cutoff * (1 + m.softening) * m.softening_reference_length / (2 * en);
}

TEST(SofteningRegularisation, TwoLinkSizesDissipateTheSameEnergyPerArea) {
  const Material m = regularised(0.012);
  const Rupture big = open_to_rupture(cohesive_pair(6e-3, 6e-3, 0.2e-3, m));    // D_init 12.2 mm
  const Rupture small = open_to_rupture(cohesive_pair(3e-3, 2.5e-3, 0.1e-3, m));  // 5.6 mm
  ASSERT_TRUE(big.broke && small.broke);
  const double g = analytic_energy_per_area(m);
  // The trapezoid rule is exact on each linear branch; the two steps that straddle a kink err by
  // at most one step's triangle (1/200 of delta_e): 1e-3 of the whole.
  EXPECT_NEAR(big.work_per_area, g, 1e-3 * g);
  EXPECT_NEAR(small.work_per_area, g, 1e-3 * g);
  EXPECT_NEAR(big.dissipated_per_area, g, 1e-2 * g);  // the bookkeeping, one step before the break
  EXPECT_NEAR(small.dissipated_per_area, g, 1e-2 * g);
  EXPECT_NEAR(small.work_per_area / big.work_per_area, 1.0, 2e-3);
}

TEST(SofteningRegularisation, ThePaperLawDissipatesInProportionToTheLinkLength) {
  const Material m;  // one zeta for every link
  const PairDriver big_pair = cohesive_pair(6e-3, 6e-3, 0.2e-3, m), small_pair = cohesive_pair(3e-3, 2.5e-3, 0.1e-3, m);
  const Rupture big = open_to_rupture(big_pair), small = open_to_rupture(small_pair);
  ASSERT_TRUE(big.broke && small.broke);
  const double length_ratio = small_pair.constants.initial_distance / big_pair.constants.initial_distance;
  EXPECT_NEAR(small.work_per_area / big.work_per_area, length_ratio, 2e-3 * length_ratio);
  EXPECT_LT(length_ratio, 0.5);  // so that the regularised test above tells the two laws apart
}

TEST(SofteningRegularisation, ALinkOfTheReferenceLengthSoftensWithZetaItself) {
  const double d_init = 12.2e-3;
  PairDriver regular = cohesive_pair(6e-3, 6e-3, 0.2e-3, regularised(d_init));
  const PairDriver paper = cohesive_pair(6e-3, 6e-3, 0.2e-3, Material{});
  EXPECT_NEAR(link_softening(regular.constants.initial_distance, regular.settings), 13.0, 1e-12);
  const Rupture a = open_to_rupture(regular), b = open_to_rupture(paper);
  EXPECT_NEAR(a.broke_at_opening, b.broke_at_opening, 1e-9 * b.broke_at_opening);
}

TEST(SofteningRegularisation, ALinkLongerThanTheBandBreaksAtItsPeak) {
  // (1 + 13) x 0.5 mm = 7 mm < D_init = 12.2 mm: no softening branch can keep the energy.
  const PairDriver p = cohesive_pair(6e-3, 6e-3, 0.2e-3, regularised(0.5e-3));
  EXPECT_EQ(link_softening(p.constants.initial_distance, p.settings), 0.0);
  const Rupture r = open_to_rupture(p);
  ASSERT_TRUE(r.broke);
  EXPECT_LE(r.broke_at_opening, p.peak_opening() * (1 + 1e-2));
}

TEST(SofteningRegularisation, ZetaScalesInverselyWithTheLinkLength) {
  LawSettings s = law_settings(regularised(0.01));
  // (1 + zeta_link) D_init = (1 + 13) 0.01 m
  for (double d : {0.004, 0.007, 0.01, 0.014})
    EXPECT_NEAR((1 + link_softening(d, s)) * d, 0.14, 1e-15) << d;
  s.softening_length = 0;  // off: the paper's one zeta
  EXPECT_EQ(link_softening(0.004, s), s.softening);
}

}  // namespace
}  // namespace cdem::lawtest
