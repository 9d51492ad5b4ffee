// Links from a packing: coordination reached by bisection on lambda, constants per link,
// platen groups, compactness, and the refusal of bad packings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "assembly/assembly.hpp"
#include "core/error.hpp"
#include "laws/stiffness.hpp"
#include "support/lattice_packing.hpp"

namespace cdem {
namespace {

const SpherePacking specimen = testing::fcc_packing(8, 4, 4, 0.02, 0.004, 0.008, 0.1, 3);

TEST(Assembly, ReachesTheTargetCoordinationWithinTolerance) {
  for (double z : {6.0, 10.0, 12.0}) {
    AssemblyOptions o;
    o.coordination = z;
    const Assembly a = assemble(specimen, Material{}, o);
    EXPECT_NEAR(a.coordination, z, 0.05) << "target " << z;
    EXPECT_NEAR(2.0 * a.links.size() / a.spheres.size(), a.coordination, 1e-12);
    EXPECT_GE(a.lambda, 0.0);
    EXPECT_GT(a.coordination_interior, a.coordination);  // surface DEs have fewer neighbours
  }
}

TEST(Assembly, LinksAreExactlyThePairsWithinLambda) {
  const Assembly a = assemble(specimen, Material{}, AssemblyOptions{});
  std::set<std::pair<std::uint32_t, std::uint32_t>> linked;
  for (const auto& l : a.links) linked.insert({l[0], l[1]});
  const auto& s = a.spheres;
  for (std::uint32_t i = 0; i < s.size(); ++i)
    for (std::uint32_t j = i + 1; j < s.size(); ++j) {
      const bool within = a.lambda * (s.radius[i] + s.radius[j]) >= norm(s.centre[j] - s.centre[i]);
      ASSERT_EQ(within, linked.count({i, j}) == 1) << i << "," << j;
    }
}

TEST(Assembly, EachLinkCarriesItsOwnConstantsAtItsInitialDistance) {
  Material m;
  const Assembly a = assemble(specimen, m, AssemblyOptions{});
  for (std::size_t k = 0; k < a.links.size(); k += 97) {
    const auto [i, j] = a.links[k];
    const double d = norm(a.spheres.centre[j] - a.spheres.centre[i]);
    const InteractionConstants expected = interaction_constants(a.spheres.radius[i], a.spheres.radius[j], d, m);
    EXPECT_DOUBLE_EQ(a.constants[k].initial_distance, d);
    EXPECT_DOUBLE_EQ(a.constants[k].normal_stiffness, expected.normal_stiffness);
    EXPECT_DOUBLE_EQ(a.constants[k].rolling_stiffness, expected.rolling_stiffness);
    EXPECT_DOUBLE_EQ(a.constants[k].interaction_area, M_PI * std::pow(std::min(a.spheres.radius[i], a.spheres.radius[j]), 2));
  }
}

TEST(Assembly, PlatensAreTheDEsNearTheEndsOfX) {
  AssemblyOptions o;
  o.platen_thickness = 0.03;
  const Assembly a = assemble(specimen, Material{}, o);
  int low = 0, high = 0;
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    const double x = a.spheres.centre[i].x;
    const std::uint8_t expected = x < a.box_min.x + 0.03 ? platen_low_x : (x > a.box_max.x - 0.03 ? platen_high_x : specimen_group);
    EXPECT_EQ(a.group[i], expected);
    low += a.group[i] == platen_low_x;
    high += a.group[i] == platen_high_x;
  }
  EXPECT_GT(low, 0);
  EXPECT_GT(high, 0);
}

TEST(Assembly, CompactnessIsSolidOverBoxVolume) {
  const Assembly a = assemble(specimen, Material{}, AssemblyOptions{});
  double solid = 0;
  for (double r : specimen.radius) solid += 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(a.compactness, solid / a.volume(), 1e-12);
  EXPECT_GT(a.compactness, 0.0);
  EXPECT_LT(a.compactness, 0.75);
}

TEST(Assembly, RenumberingKeepsTheSpheres) {
  const Assembly a = assemble(specimen, Material{}, AssemblyOptions{});
  ASSERT_EQ(a.source_index.size(), specimen.size());
  std::vector<std::uint32_t> sorted = a.source_index;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    EXPECT_EQ(a.spheres.centre[i], specimen.centre[a.source_index[i]]);
    EXPECT_EQ(a.spheres.radius[i], specimen.radius[a.source_index[i]]);
  }
}

TEST(Assembly, RefusesBadPackings) {
  SpherePacking one;
  one.centre = {{0, 0, 0}};
  one.radius = {0.01};
  EXPECT_THROW(assemble(one, Material{}, AssemblyOptions{}), InputError);
  SpherePacking bad = specimen;
  bad.radius[3] = -1;
  EXPECT_THROW(assemble(bad, Material{}, AssemblyOptions{}), InputError);
  AssemblyOptions impossible;
  impossible.coordination = 1000;
  EXPECT_THROW(assemble(specimen, Material{}, impossible), InputError);
}

TEST(Assembly, RefusesCoincidentCentresNamingThem) {
  SpherePacking twin = specimen;
  twin.centre[5] = twin.centre[9];
  try {
    assemble(twin, Material{}, AssemblyOptions{});
    FAIL() << "a duplicated sphere was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("5"), std::string::npos) << what;
    EXPECT_NE(what.find("9"), std::string::npos) << what;
    EXPECT_NE(what.find("same centre"), std::string::npos) << what;
  }
}

// lambda >= 1 (MODEL.md 1.2): in a packing whose spheres overlap, every overlapping pair is linked
// even when that exceeds the target coordination.
TEST(Assembly, LambdaIsNeverBelowOne) {
  const SpherePacking dense = testing::fcc_packing(3, 3, 3, 0.02, 0.0085, 0.0095, 0.02, 4);
  AssemblyOptions o;
  o.coordination = 4;
  const Assembly a = assemble(dense, Material{}, o);
  EXPECT_EQ(a.lambda, 1.0);
  EXPECT_GT(a.coordination, 4.0);
  for (std::uint32_t i = 0; i < a.spheres.size(); ++i)
    for (std::uint32_t j = i + 1; j < a.spheres.size(); ++j) {
      if (norm(a.spheres.centre[j] - a.spheres.centre[i]) < a.spheres.radius[i] + a.spheres.radius[j]) {
        ASSERT_TRUE(std::find(a.links.begin(), a.links.end(), std::array<std::uint32_t, 2>{i, j}) != a.links.end());
      }
    }
}

}  // namespace
}  // namespace cdem
