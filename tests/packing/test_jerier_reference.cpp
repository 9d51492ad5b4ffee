// The paper's reference box, 0.45 x 0.20 x 0.20 m, meshed by Gmsh as `cdem pack` meshes it
// (examples/specimen_c50_box.yaml), against the paper's reference specimen (docs/model.md 3): at 4 tets per
// width about 8 600 DEs (paper: 8 630), mean radius 0.55-0.65 cm, rmax / rmin = 3, compactness
// >= 0.60 (paper: 0.601); at 7, about 48 000 DEs (paper: 48 243), compactness >= 0.61 (0.611).
//
// Both are checked with the examples' setting: the structured mesh (the default for a box, as the
// paper's Figure 2) stopped at compactness 0.615 (specimen.target_compactness), which gives 8 952
// DEs at 4 tets per width and 44 422 at 7 (docs/performance.md "Packing"). Both print the count,
// mean radius and compactness after each stage: ./cdem_tests --gtest_filter='JerierReference.*'.
// The wall time is the benchmark's (bench/bench_packing.cpp: cdem_microbench
// --benchmark_filter=JerierReference), not a test's: a loaded machine must not fail a test.
#include <cstdio>

#include <gtest/gtest.h>

#include "geometry/mesher.hpp"
#include "packing/jerier.hpp"

namespace cdem {
namespace {

struct Reference {
  SpherePacking packing;
  PackingStats stats;
};

Reference pack_reference_box(double tets_per_width, double target_compactness) {
  SpecimenConfig s;  // the defaults: the 0.45 x 0.20 x 0.20 m box, radius ratio 3, seed 1
  s.tets_per_width = tets_per_width;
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

TEST(JerierReference, SevenTetsPerWidth) {
  const Reference r = pack_reference_box(7, 0.615);
  const PackingStats& s = r.stats;
  EXPECT_NEAR(static_cast<double>(r.packing.size()), 48000, 0.10 * 48000);  // 44 422 measured
  EXPECT_NEAR(s.radius_max / s.radius_min, 3.0, 0.03);
  EXPECT_GE(s.compactness, 0.61);  // 0.615
}

}  // namespace
}  // namespace cdem
