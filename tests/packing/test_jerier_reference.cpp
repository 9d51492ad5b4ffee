// Measurements on the paper's reference box, 0.45 x 0.20 x 0.20 m (too slow for CI: disabled).
//   ./cdem_tests --gtest_also_run_disabled_tests --gtest_filter='JerierReference.*'
// prints, per mesh, the count, mean radius, compactness and seconds after each stage, for the
// steps in MODEL.md's order and with the push-and-shrink of step 10 applied before filling.
#include <cstdio>

#include <gtest/gtest.h>

#include "packing/jerier.hpp"
#include "support/tet_box.hpp"

namespace cdem {
namespace {

PackingStats measure(const char* name, std::array<int, 3> cells, double jitter, bool boundary_first) {
  const TetMesh mesh = cdem::testing::box_tet_mesh({0.45, 0.20, 0.20}, cells, jitter, 7);
  JerierOptions o;
  o.boundary_before_fill = boundary_first;
  PackingStats s;
  const SpherePacking p = jerier_packing(mesh, o, &s);
  std::printf("%s cells %dx%dx%d jitter %.2f%s: mean edge %.4f m, rmin %.2f rmax %.2f mm\n", name, cells[0], cells[1],
              cells[2], jitter, boundary_first ? ", boundary first" : "", s.mean_edge, 1e3 * s.rmin, 1e3 * s.rmax);
  for (const PackingStage& st : s.stages)
    std::printf("  %-13s %7zu spheres  compactness %.4f  %6.3f s\n", st.name.c_str(), st.count, st.compactness,
                st.seconds);
  std::printf("  => %zu spheres, mean radius %.3f cm (rapp L = %.3f cm), compactness %.4f (probe %.4f), %.2f s\n",
              p.size(), 100 * s.rmean, 100 * s.rmean_target, s.compactness, s.probe_compactness, s.seconds);
  return s;
}

TEST(JerierReference, DISABLED_PaperBox) {
  for (bool first : {false, true}) {
    // Element size 0.05 m (4 across 0.20 m): a mean edge of 0.062 m, as Gmsh gives for size 0.05.
    measure("size 0.05", {9, 4, 4}, 0, first);
    // A mean edge of 0.05 m (MODEL.md's reading of "4 tets across").
    const PackingStats s = measure("edge 0.05", {11, 5, 5}, 0, first);
    EXPECT_GE(s.compactness, 0.60);
    EXPECT_LT(s.seconds, 10.0);
    measure("edge 0.05", {11, 5, 5}, 0.15, first);
    // 7 across: element size 0.0286 m (mean edge 0.036 m).
    measure("size 0.0286", {16, 7, 7}, 0, first);
  }
}

}  // namespace
}  // namespace cdem
