// Does one set of parameters give the same concrete on another packing? The paper's method relies
// on it: calibrate on one specimen, then use the parameters at another resolution or size. On a
// small prism (0.20 x 0.10 x 0.10 m) with the paper's C50 parameters, the default specimen (the
// jittered grid and the linked skin, docs/physics-notes.md "What transfers") must give the same
// tensile strength at two resolutions, 3 and 5 tetrahedra per width, within three times the
// scatter between two seeds (at least 3 %), and the same elastic modulus within 3 %. The exact grid
// with the paper's bare skin (mesh_jitter 0, skin bare) is printed beside it: its ft moved by
// +18 % from 4 to 7 tets per width on the reference prism (docs/paper-reproduction.md, Table 7).
// Measured on 2026-12-22: the default +0.9 % (3 813 and 15 483 DEs; seed scatter 0.6 %, so the
// tolerance is 3 %), the exact grid with the bare skin +6.7 %, which would fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/floating_point.hpp"
#include "input/case.hpp"
#include "lab/specimen.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {
namespace {

const std::string small_case = CDEM_SOURCE_DIR "/examples/c50_small.yaml";

struct Strength {
  double tensile_strength = 0, young_modulus = 0;
  std::size_t particles = 0;
};

Strength tension(double tets_per_width, std::uint64_t seed, const std::vector<std::string>& extra = {}) {
  flush_subnormals_to_zero();
  std::vector<std::string> o = {"output.progress_every_seconds=0", "specimen.box_mesh=structured", "specimen.element_size=null",
                                "specimen.tets_per_width=" + std::to_string(tets_per_width),
                                "specimen.seed=" + std::to_string(seed), "test.type=[tension]"};
  o.insert(o.end(), extra.begin(), extra.end());
  const Case c = load_case(small_case, o);
  const SpecimenBuild b = build_specimen(c);
  UniaxialTest test(b.assembly, c, TestKind::tension);
  while (!test.advance(1000000, {})) {
  }
  const TestResult r = test.result();
  std::printf("  %g tets per width, seed %llu%s: %zu DEs, ft %.3f MPa, E %.2f GPa\n", tets_per_width,
              static_cast<unsigned long long>(seed), extra.empty() ? "" : " (exact grid, bare skin)",
              b.assembly.spheres.size(), 1e-6 * r.peak_stress, 1e-9 * r.young_modulus);
  return {r.peak_stress, r.young_modulus, b.assembly.spheres.size()};
}

TEST(Transfer, TheDefaultSpecimenGivesTheSameStrengthAtTwoResolutions) {
  const Strength coarse = tension(3, 1), coarse2 = tension(3, 2), fine = tension(5, 1);
  ASSERT_GT(fine.particles, 2 * coarse.particles);
  // The sd of ft between packings, from two seeds: |a - b| / sqrt(2).
  const double scatter = std::abs(coarse.tensile_strength - coarse2.tensile_strength) / std::sqrt(2.0) /
                         (0.5 * (coarse.tensile_strength + coarse2.tensile_strength));
  const double tolerance = std::max(0.03, 3 * scatter);
  const double coarse_mean = 0.5 * (coarse.tensile_strength + coarse2.tensile_strength);
  const double gap = fine.tensile_strength / coarse_mean - 1;
  const Strength exact_coarse = tension(3, 1, {"specimen.mesh_jitter=0", "specimen.skin=bare"});
  const Strength exact_fine = tension(5, 1, {"specimen.mesh_jitter=0", "specimen.skin=bare"});
  std::printf("ft from 3 to 5 tets per width: %+.1f %% (tolerance %.1f %%, seed scatter %.1f %%); exact grid, bare skin: "
              "%+.1f %%\n", 100 * gap, 100 * tolerance, 100 * scatter,
              100 * (exact_fine.tensile_strength / exact_coarse.tensile_strength - 1));
  EXPECT_LT(std::abs(gap), tolerance);
  EXPECT_NEAR(fine.young_modulus / coarse.young_modulus, 1.0, 0.03);
}

// The platens' lateral restraint reaches a larger share of a squat specimen: the paper's Table 2
// specimens with H = 0.25 m lost 7-8 % of their Poisson ratio with linked (`free`) platens, and kept
// it within 2 % with frictionless ones (docs/transfer.md "Size and shape"). Here the same on the
// small prism (0.20 x 0.10 x 0.10 m) and a squat slab (0.10 x 0.20 x 0.20 m), at the reference element
// size. Measured on 2026-12-22 (seed 1): nu 0.2138 / 0.2240 on the prism and 0.1965 / 0.2347 on the
// slab (free / frictionless), so frictionless raises nu by x1.05 on the prism and x1.19 on the slab.
double elastic_poisson_ratio(const std::string& size, const std::string& platens) {
  flush_subnormals_to_zero();
  const Case c = load_case(small_case, {"output.progress_every_seconds=0", "test.type=[elastic]",
                                        "specimen.size=" + size, "test.platen_lateral=" + platens});
  const SpecimenBuild b = build_specimen(c);
  UniaxialTest test(b.assembly, c, TestKind::elastic);
  while (!test.advance(1000000, {})) {
  }
  const double nu = test.result().poisson_ratio;
  std::printf("  %s, %s platens: %zu DEs, nu %.4f\n", size.c_str(), platens.c_str(), b.assembly.spheres.size(), nu);
  return nu;
}

TEST(Transfer, FrictionlessPlatensFreeASquatSpecimenMoreThanASlenderOne) {
  const double prism_free = elastic_poisson_ratio("[0.2,0.1,0.1]", "free");
  const double prism = elastic_poisson_ratio("[0.2,0.1,0.1]", "frictionless");
  const double slab_free = elastic_poisson_ratio("[0.1,0.2,0.2]", "free");
  const double slab = elastic_poisson_ratio("[0.1,0.2,0.2]", "frictionless");
  // Removing the restraint raises nu, and more where the platens are closer to the whole gauge.
  EXPECT_GT(prism / prism_free, 1.0);
  EXPECT_GT(slab / slab_free, prism / prism_free + 0.08);
  // The slab's nu then lies nearer the prism's than with linked platens.
  EXPECT_LT(std::abs(slab / prism - 1), std::abs(slab_free / prism_free - 1));
}

}  // namespace
}  // namespace cdem
