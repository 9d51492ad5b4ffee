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
    o.coordination_over = CoordinationCount::all;
    const Assembly a = assemble(specimen, o);
    EXPECT_NEAR(a.coordination, z, 0.05) << "target " << z;
    EXPECT_NEAR(2.0 * a.links.size() / a.spheres.size(), a.coordination, 1e-12);
    EXPECT_GE(a.lambda, 0.0);
    EXPECT_GT(a.coordination_interior, a.coordination);  // surface DEs have fewer neighbours
    o.coordination_over = CoordinationCount::interior;
    const Assembly b = assemble(specimen, o);
    EXPECT_NEAR(b.coordination_interior, z, 0.05) << "target " << z;
    EXPECT_LT(b.lambda, a.lambda);  // the interior is reached with fewer links than the all-DE count needs
    EXPECT_LT(b.coordination, z);
  }
}

// A face-centred cubic lattice of touching equal spheres: every interior DE has exactly 12 neighbours
// at D = Ra + Rb, and the next shell lies at sqrt(2) times that distance (6 more).
TEST(Assembly, InteriorCountOfAnFccLatticeIsItsTwelveTouchingNeighbours) {
  const double spacing = 0.02, r = spacing / (2 * std::sqrt(2.0));
  const SpherePacking fcc = testing::fcc_packing(6, 6, 6, spacing, r, r, 0.0, 1);
  AssemblyOptions o;
  o.coordination = 12;
  const Assembly interior = assemble(fcc, o);
  EXPECT_NEAR(interior.lambda, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(interior.coordination_interior, 12.0);
  EXPECT_LT(interior.coordination, 12.0);  // the surface DEs miss the neighbours beyond the faces
  EXPECT_GT(interior.interior_particles, 0u);
  for (std::size_t i = 0; i < interior.spheres.size(); ++i)
    EXPECT_EQ(interior.near_surface[i], !(interior.surface_distance[i] > 2 * r)) << i;

  o.coordination_over = CoordinationCount::all;
  const Assembly all = assemble(fcc, o);
  EXPECT_GE(all.lambda, std::sqrt(2.0) * (1 - 1e-12));  // the second shell is needed to make up for the surface
  EXPECT_GT(all.coordination_interior, 16.0);  // DEs just deeper than 2 rmax miss a few second neighbours
  EXPECT_DOUBLE_EQ(all.coordination_profile.back().coordination, 18.0);
  EXPECT_GE(all.coordination, 12.0);
}

// The profile partitions the DEs by their distance to the surface: counts and link ends add up,
// bands are contiguous, and the deepest band of the lattice has its bulk coordination.
TEST(Assembly, CoordinationProfileAddsUpToTheWholeSpecimen) {
  const double spacing = 0.02, r = spacing / (2 * std::sqrt(2.0));
  const Assembly a = assemble(testing::fcc_packing(6, 6, 6, spacing, r, r, 0.0, 1), AssemblyOptions{});
  ASSERT_GE(a.coordination_profile.size(), 3u);
  std::size_t count = 0;
  double ends = 0;
  for (std::size_t k = 0; k < a.coordination_profile.size(); ++k) {
    const CoordinationBand& b = a.coordination_profile[k];
    count += b.particles;
    ends += b.coordination * static_cast<double>(b.particles);
    if (k > 0) {
      EXPECT_EQ(b.from, a.coordination_profile[k - 1].to);
    }
  }
  EXPECT_EQ(count, a.spheres.size());
  EXPECT_NEAR(ends, 2.0 * static_cast<double>(a.links.size()), 1e-9);
  EXPECT_FALSE(std::isfinite(a.coordination_profile.back().to));
  EXPECT_DOUBLE_EQ(a.coordination_profile.back().coordination, 12.0);
  EXPECT_LT(a.coordination_profile[1].coordination, 12.0);  // the DEs on the faces
}

// specimen.skin: linked adds links between skin DEs only (each end's own coefficient must reach
// it), so the interior keeps every link and only those; the skin DEs gain.
TEST(Assembly, LinkedSkinAddsLinksBetweenSkinDEsOnly) {
  AssemblyOptions o;
  const Assembly bare = assemble(specimen, o);
  o.link_skin = true;
  const Assembly linked = assemble(specimen, o);
  ASSERT_EQ(bare.lambda, linked.lambda);
  std::vector<int> before(bare.spheres.size()), after(bare.spheres.size());
  for (const auto& l : bare.links) ++before[l[0]], ++before[l[1]];
  for (const auto& l : linked.links) ++after[l[0]], ++after[l[1]];
  double skin_before = 0, skin_after = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (!bare.near_surface[i]) {
      EXPECT_EQ(after[i], before[i]) << i;
    } else {
      EXPECT_GE(after[i], before[i]) << i;
      skin_before += before[i], skin_after += after[i];
    }
  }
  EXPECT_GT(skin_after, 1.2 * skin_before);
  EXPECT_EQ(linked.coordination_interior, bare.coordination_interior);
  for (const auto& l : linked.links) {
    if (!std::binary_search(bare.links.begin(), bare.links.end(), l)) {
      EXPECT_TRUE(linked.near_surface[l[0]] && linked.near_surface[l[1]]);
    }
  }
}

TEST(Assembly, SurfaceDistancesGivenAreUsedInTheInputOrder) {
  const double spacing = 0.02, r = spacing / (2 * std::sqrt(2.0));
  const SpherePacking fcc = testing::fcc_packing(4, 4, 4, spacing, r, r, 0.0, 1);
  AssemblyOptions o;
  o.coordination = 6;
  o.surface_distance.resize(fcc.size());
  for (std::size_t i = 0; i < fcc.size(); ++i) o.surface_distance[i] = fcc.centre[i].x;  // a surface at x = 0 only
  const Assembly a = assemble(fcc, o);
  for (std::size_t i = 0; i < a.spheres.size(); ++i) EXPECT_EQ(a.surface_distance[i], a.spheres.centre[i].x);
  o.surface_distance.pop_back();
  EXPECT_THROW(assemble(fcc, o), InputError);
}

TEST(Assembly, LinksAreExactlyThePairsWithinLambda) {
  const Assembly a = assemble(specimen, AssemblyOptions{});
  std::set<std::pair<std::uint32_t, std::uint32_t>> linked;
  for (const auto& l : a.links) linked.insert({l[0], l[1]});
  const auto& s = a.spheres;
  for (std::uint32_t i = 0; i < s.size(); ++i)
    for (std::uint32_t j = i + 1; j < s.size(); ++j) {
      const bool within = a.lambda * (s.radius[i] + s.radius[j]) >= norm(s.centre[j] - s.centre[i]);
      ASSERT_EQ(within, linked.count({i, j}) == 1) << i << "," << j;
    }
}

// The rule of docs/model.md 1.2 by brute force over every pair within 3 (Ra + Rb), against the
// assembly's search that starts narrow and widens: lambda is the smallest ratio D / (Ra + Rb) at
// which the counted link ends reach the target; a skin DE's own coefficient (linked skin) is the
// ratio of its Z-th nearest pair. Targets up to Z = 40 need lambda well beyond the first search.
TEST(Assembly, TheWideningSearchLinksAsTheWholeRangeWould) {
  for (const bool link_skin : {false, true})
    for (const double z : {12.0, 24.0, 40.0}) {
      AssemblyOptions o;
      o.coordination = z;
      o.link_skin = link_skin;
      const Assembly a = assemble(specimen, o);
      const auto& s = a.spheres;
      struct Pair {
        std::uint32_t i, j;
        double ratio;
      };
      std::vector<Pair> pairs;
      for (std::uint32_t i = 0; i < s.size(); ++i)
        for (std::uint32_t j = i + 1; j < s.size(); ++j) {
          const double ratio = norm(s.centre[j] - s.centre[i]) / (s.radius[i] + s.radius[j]);
          if (ratio <= 3.0) pairs.push_back({i, j, ratio});
        }
      std::vector<Pair> by_ratio = pairs;
      std::stable_sort(by_ratio.begin(), by_ratio.end(), [](const Pair& p, const Pair& q) { return p.ratio < q.ratio; });
      double ends = 0, lambda = 0;
      for (const Pair& p : by_ratio) {
        ends += double(!a.near_surface[p.i]) + double(!a.near_surface[p.j]);
        if (ends >= z * static_cast<double>(a.interior_particles)) {
          lambda = p.ratio;
          break;
        }
      }
      ASSERT_GT(lambda, 0.0) << "target " << z;
      EXPECT_GE(a.lambda, lambda) << "target " << z;
      EXPECT_LE(a.lambda, lambda * (1 + 1e-13)) << "target " << z;
      if (z == 40.0) {
        EXPECT_GT(a.lambda, 2.0);  // the case the first search (1.6) cannot decide
      }
      std::vector<double> own(s.size(), a.lambda);
      if (link_skin) {
        std::vector<std::vector<double>> near(s.size());
        for (const Pair& p : pairs) near[p.i].push_back(p.ratio), near[p.j].push_back(p.ratio);
        for (std::size_t i = 0; i < s.size(); ++i) {
          if (!a.near_surface[i]) continue;
          std::sort(near[i].begin(), near[i].end());
          own[i] = std::max(a.lambda, near[i][std::min<std::size_t>(near[i].size(), std::ceil(z)) - 1]);
        }
      }
      std::vector<std::array<std::uint32_t, 2>> expected;
      for (const Pair& p : pairs)
        if (p.ratio <= std::min(own[p.i], own[p.j])) expected.push_back({p.i, p.j});
      EXPECT_EQ(a.links, expected) << "target " << z << (link_skin ? ", linked skin" : "");
    }
}

TEST(Assembly, EachLinkIsStressFreeAtItsInitialDistance) {
  const Assembly a = assemble(specimen, AssemblyOptions{});
  ASSERT_EQ(a.link_distance.size(), a.links.size());
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    const auto [i, j] = a.links[k];
    EXPECT_EQ(a.link_distance[k], norm(a.spheres.centre[j] - a.spheres.centre[i])) << k;
  }
}

TEST(Assembly, PlatensAreTheDEsNearTheEndsOfX) {
  AssemblyOptions o;
  o.platen_thickness = 0.03;
  const Assembly a = assemble(specimen, o);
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
  const Assembly a = assemble(specimen, AssemblyOptions{});
  double solid = 0;
  for (double r : specimen.radius) solid += 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(a.compactness, solid / a.volume(), 1e-12);
  EXPECT_GT(a.compactness, 0.0);
  EXPECT_LT(a.compactness, 0.75);
}

TEST(Assembly, RenumberingKeepsTheSpheres) {
  const Assembly a = assemble(specimen, AssemblyOptions{});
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
  EXPECT_THROW(assemble(one, AssemblyOptions{}), InputError);
  SpherePacking bad = specimen;
  bad.radius[3] = -1;
  EXPECT_THROW(assemble(bad, AssemblyOptions{}), InputError);
  AssemblyOptions impossible;
  impossible.coordination = 1000;
  EXPECT_THROW(assemble(specimen, impossible), InputError);
  AssemblyOptions too_thin;  // no DE lies 2 rmax deep in a slab one cell thick
  EXPECT_THROW(assemble(testing::fcc_packing(6, 6, 1, 0.02, 0.007, 0.007, 0.0, 1), too_thin), InputError);
}

TEST(Assembly, RefusesCoincidentCentresNamingThem) {
  SpherePacking twin = specimen;
  twin.centre[5] = twin.centre[9];
  try {
    assemble(twin, AssemblyOptions{});
    FAIL() << "a duplicated sphere was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("5"), std::string::npos) << what;
    EXPECT_NE(what.find("9"), std::string::npos) << what;
    EXPECT_NE(what.find("same centre"), std::string::npos) << what;
  }
}

// lambda >= 1 (docs/model.md 1.2): in a packing whose spheres overlap, every overlapping pair is linked
// even when that exceeds the target coordination.
TEST(Assembly, LambdaIsNeverBelowOne) {
  const SpherePacking dense = testing::fcc_packing(3, 3, 3, 0.02, 0.0085, 0.0095, 0.02, 4);
  AssemblyOptions o;
  o.coordination = 4;
  o.coordination_over = CoordinationCount::all;
  const Assembly a = assemble(dense, o);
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
