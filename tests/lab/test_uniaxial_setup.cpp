// The uniaxial set-up: platens at opposite velocities along x, the cross-section from the volume,
// and the refusal of platen layers that leave no specimen between them.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "input/case.hpp"
#include "lab/uniaxial_setup.hpp"
#include "support/lattice_packing.hpp"

namespace cdem {
namespace {

Assembly small_prism(double platen_thickness) {
  AssemblyOptions o;
  o.platen_thickness = platen_thickness;
  return assemble(testing::fcc_packing(6, 2, 2, 0.02, 0.005, 0.0075, 0.05, 2), o);
}

TEST(LabUniaxial, PlatensMoveTowardEachOtherInCompressionAndApartInTension) {
  Case c;
  c.specimen.platen_thickness = 0.015;
  c.test.strain_rate = 0.1;
  const Assembly a = small_prism(0.015);
  const UniaxialGeometry g = uniaxial_geometry(a, 0.015);
  Simulation comp = make_uniaxial_simulation(a, c, LoadDirection::compression, c.test.strain_rate);
  Simulation tens = make_uniaxial_simulation(a, c, LoadDirection::tension, c.test.strain_rate);
  EXPECT_NEAR(comp.groups()[0].velocity.x, 0.5 * 0.1 * g.net_length, 1e-15);   // low-x platen, +x
  EXPECT_NEAR(comp.groups()[1].velocity.x, -0.5 * 0.1 * g.net_length, 1e-15);  // high-x platen, -x
  EXPECT_EQ(tens.groups()[0].velocity.x, -comp.groups()[0].velocity.x);
  EXPECT_FALSE(comp.groups()[0].prescribe[1]);  // lateral motion free by default
  EXPECT_NEAR(g.area * (a.box_max.x - a.box_min.x), a.specimen_volume, 1e-15);
}

// A frictionless platen is pistons: the links between two DEs of one platen are dropped, every
// other link is kept (those between the platens and the specimen carry the load), and the pistons
// slide without rolling; a free platen keeps every link and lets its DEs roll.
TEST(LabUniaxial, FrictionlessPlatensAreNotLinkedWithinThemselves) {
  Case c;
  c.specimen.platen_thickness = 0.015;
  const Assembly a = small_prism(0.015);
  std::size_t within = 0, to_specimen = 0;
  for (const auto& [i, j] : a.links) {
    within += a.group[i] != 0 && a.group[i] == a.group[j];
    to_specimen += (a.group[i] == 0) != (a.group[j] == 0);
  }
  ASSERT_GT(within, 0u);
  ASSERT_GT(to_specimen, 0u);
  EXPECT_EQ(c.test.platen_lateral, PlatenLateral::frictionless);  // the default
  Simulation frictionless = make_uniaxial_simulation(a, c, LoadDirection::compression, 0.1);
  EXPECT_EQ(frictionless.link_count(), a.links.size() - within);
  EXPECT_FALSE(frictionless.groups()[0].prescribe[1]);
  EXPECT_TRUE(frictionless.groups()[0].fix_rotation);  // pistons slide but do not roll
  c.test.platen_lateral = PlatenLateral::free;
  Simulation free = make_uniaxial_simulation(a, c, LoadDirection::compression, 0.1);
  EXPECT_EQ(free.link_count(), a.links.size());
  EXPECT_FALSE(free.groups()[0].prescribe[1]);
  EXPECT_FALSE(free.groups()[0].fix_rotation);
}

// The bench's solver takes the assembly apart as it builds itself: the same solver, step for
// step, with nothing of the assembly left behind.
TEST(LabUniaxial, ASolverFromAConsumedAssemblyIsTheSame) {
  Case c;
  c.specimen.platen_thickness = 0.015;
  c.test.strain_rate = 0.1;
  const Assembly a = small_prism(0.015);
  Assembly taken = a;
  Simulation kept = make_uniaxial_simulation(a, c, LoadDirection::compression, c.test.strain_rate);
  Simulation consumed = make_uniaxial_simulation(std::move(taken), c, LoadDirection::compression, c.test.strain_rate);
  EXPECT_EQ(taken.spheres.size() + taken.links.size() + taken.link_distance.size() + taken.group.size(), 0u);
  ASSERT_GT(a.links.size(), 0u);
  EXPECT_EQ(consumed.link_count(), kept.link_count());
  EXPECT_EQ(consumed.time_step(), kept.time_step());
  kept.run(50);
  consumed.run(50);
  for (std::size_t i = 0; i < a.spheres.size(); ++i)
    ASSERT_EQ(consumed.particles().position[i], kept.particles().position[i]) << "particle " << i;
  EXPECT_NE(kept.particles().position[0], a.spheres.centre[0]) << "the platens must have moved";
}

TEST(LabUniaxial, TensionTakesItsOwnRateAndFixedPlatensHoldLateralMotionAndRotation) {
  Case c;
  c.specimen.platen_thickness = 0.015;
  c.test.strain_rate = 0.1;
  c.test.strain_rate_tension = 0.02;
  c.test.platen_lateral = PlatenLateral::fixed;
  const Assembly a = small_prism(0.015);
  const double half_length = 0.5 * uniaxial_geometry(a, 0.015).net_length;
  Simulation comp = make_uniaxial_simulation(a, c, LoadDirection::compression, strain_rate(c, a, TestKind::compression));
  Simulation tens = make_uniaxial_simulation(a, c, LoadDirection::tension, strain_rate(c, a, TestKind::tension));
  EXPECT_NEAR(comp.groups()[0].velocity.x, 0.1 * half_length, 1e-15);
  EXPECT_NEAR(tens.groups()[0].velocity.x, -0.02 * half_length, 1e-15);
  for (const VelocityGroup& g : comp.groups()) {
    EXPECT_TRUE(g.prescribe[0] && g.prescribe[1] && g.prescribe[2]);
    EXPECT_EQ(g.velocity.y, 0.0);
    EXPECT_EQ(g.velocity.z, 0.0);
    EXPECT_TRUE(g.fix_rotation);
  }
}

// The elastic test's own rate: given, or derived so that the kinetic energy of the imposed linear
// velocity field, rho rate^2 L^3 A / 24, is half of 1e-3 x the elastic energy E eps^2 A L / 2 at the
// first strain of the fit window.
TEST(LabUniaxial, ElasticTestRunsAtItsOwnQuasiStaticRate) {
  Case c;
  c.specimen.platen_thickness = 0.015;
  c.test.strain_rate = 0.5;
  const Assembly a = small_prism(0.015);
  const double L = uniaxial_geometry(a, 0.015).net_length;
  const double rate = strain_rate(c, a, TestKind::elastic);
  EXPECT_EQ(rate, quasi_static_elastic_rate(c, L));
  const double eps = c.test.elastic_test_window[0] * c.test.elastic_max_strain, rho = c.material.density;
  const double kinetic = rho * rate * rate * L * L * L / 24, elastic = c.material.young_modulus * eps * eps * L / 2;
  EXPECT_NEAR(kinetic / elastic, 0.5e-3, 1e-12);
  EXPECT_LT(rate, c.test.strain_rate);
  c.test.strain_rate_elastic = 0.3;
  EXPECT_EQ(strain_rate(c, a, TestKind::elastic), 0.3);
  EXPECT_EQ(strain_rate(c, a, TestKind::compression), 0.5);
}

TEST(LabUniaxial, RefusesPlatensThatLeaveNoSpecimen) {
  Case c;
  for (double thickness : {0.0, 0.07, 0.2}) {
    c.specimen.platen_thickness = thickness;
    const Assembly a = small_prism(thickness);
    EXPECT_THROW(make_uniaxial_simulation(a, c, LoadDirection::compression, c.test.strain_rate), InputError) << thickness;
  }
}

}  // namespace
}  // namespace cdem
