// The paper's reference box, 0.45 x 0.20 x 0.20 m, meshed by Gmsh as `cdem pack` meshes it
// (examples/specimen_c50_box.yaml), against the paper's reference specimen (docs/model.md 3): at 4 tets per
// width about 8 600 DEs (paper: 8 630), mean radius 0.55-0.65 cm, rmax / rmin = 3, compactness
// >= 0.60 (paper: 0.601); at 7, about 48 000 DEs (paper: 48 243), compactness >= 0.61 (0.611).
//
// Both are checked with the examples' setting: the structured mesh (the default for a box, as the
// paper's Figure 2), its nodes jittered by up to 0.15 of a cell (the default), stopped at compactness
// 0.615 (specimen.target_compactness), which gives 9 384 DEs at 4 tets per width (8 952 on the exact
// grid) and 44 422 at 7 on the exact grid (docs/performance.md "Packing"). Both print the count,
// mean radius and compactness after each stage: ./cdem_tests --gtest_filter='JerierReference.*'.
// The wall time is the benchmark's (bench/bench_packing.cpp: cdem_microbench
// --benchmark_filter=JerierReference), not a test's: a loaded machine must not fail a test.
#include <algorithm>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "geometry/mesher.hpp"
#include "packing/jerier.hpp"

namespace cdem {
namespace {

struct Reference {
  SpherePacking packing;
  PackingStats stats;
};

Reference pack_reference_box(double tets_per_width, double target_compactness, std::uint64_t seed = 1,
                             double mesh_jitter = SpecimenConfig{}.mesh_jitter) {
  SpecimenConfig s;  // the defaults: the 0.45 x 0.20 x 0.20 m box, radius ratio 3, jittered grid
  s.tets_per_width = tets_per_width;
  s.seed = seed;
  s.mesh_jitter = mesh_jitter;
  const TetMesh mesh = mesh_specimen(s);
  JerierOptions o;
  o.target_volume_compactness = target_compactness;
  Reference r;
  r.packing = jerier_packing(mesh, o, &r.stats);
  const PackingStats& st = r.stats;
  std::printf("%g tets per width, target compactness %g: %zu tets, mean edge %.4f m, rmin %.2f rmax %.2f mm\n",
              tets_per_width, target_compactness, mesh.tets.size(), st.mean_edge, 1e3 * st.rmin, 1e3 * st.rmax);
  for (const PackingStage& stage : st.stages)
    std::printf("  %-13s %7zu spheres  compactness %.4f\n", stage.name.c_str(), stage.count, stage.compactness);
  std::printf("  => %zu spheres, mean radius %.3f cm, compactness %.4f (probe %.4f)\n", r.packing.size(),
              100 * st.rmean, st.compactness, st.probe_compactness);
  return r;
}

TEST(JerierReference, FourTetsPerWidth) {
  const Reference r = pack_reference_box(4, 0.615);
  const PackingStats& s = r.stats;
  EXPECT_NEAR(static_cast<double>(r.packing.size()), 8630, 0.10 * 8630);  // 8 952 measured
  EXPECT_GE(s.rmean, 0.0055);                                             // 0.595 cm
  EXPECT_LE(s.rmean, 0.0065);
  EXPECT_NEAR(s.radius_max / s.radius_min, 3.0, 0.03);
  EXPECT_GE(s.compactness, 0.60);
}

// The share of the DEs that hold the packing's most repeated radius.
double most_repeated_radius_share(const SpherePacking& p) {
  std::map<double, std::size_t> count;
  for (double r : p.radius) ++count[r];
  std::size_t most = 0;
  for (const auto& [r, n] : count) most = std::max(most, n);
  return static_cast<double>(most) / static_cast<double>(p.size());
}

// The default packing has no lattice: each seed packs other spheres, and no radius is held by more
// than 1 % of the DEs. The exact grid (mesh_jitter 0) puts 3.8 % of its DEs on one radius (its
// nodes' quarter-edges), and packs the same spheres for any seed.
TEST(JerierReference, TheDefaultPackingIsDisorderedAndFollowsTheSeed) {
  const Reference a = pack_reference_box(4, 0.615, 1), b = pack_reference_box(4, 0.615, 2);
  for (const Reference* r : {&a, &b}) {
    EXPECT_GE(r->packing.size(), 7500u);
    EXPECT_LE(r->packing.size(), 9800u);
    EXPECT_GE(r->stats.compactness, 0.60);
    EXPECT_LE(most_repeated_radius_share(r->packing), 0.01);
  }
  EXPECT_FALSE(same_spheres(a.packing, b.packing));
  const Reference grid = pack_reference_box(4, 0.615, 1, 0), grid2 = pack_reference_box(4, 0.615, 2, 0);
  EXPECT_GT(most_repeated_radius_share(grid.packing), 0.01);
  EXPECT_TRUE(same_spheres(grid.packing, grid2.packing));
}

TEST(JerierReference, SevenTetsPerWidth) {
  const Reference r = pack_reference_box(7, 0.615);
  const PackingStats& s = r.stats;
  EXPECT_NEAR(static_cast<double>(r.packing.size()), 48000, 0.10 * 48000);  // 44 422 measured
  EXPECT_NEAR(s.radius_max / s.radius_min, 3.0, 0.03);
  EXPECT_GE(s.compactness, 0.61);  // 0.615
}

}  // namespace
}  // namespace cdem
