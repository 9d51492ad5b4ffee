// Specimens go through the same mesh -> packing -> links chain with the same guarantees: every
// sphere inside the solid, none in an opening, Z on target, an isotropic fabric (the paper's Fig. 7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <numbers>

#include "assembly/fabric.hpp"
#include "input/case.hpp"
#include "lab/specimen.hpp"

namespace cdem {
namespace {

// 1e-4 rmin: the packing's overlap tolerance, also its tolerance against the boundary.
double tolerance(const Assembly& a) {
  double r_min = a.spheres.radius.front();
  for (double r : a.spheres.radius) r_min = std::min(r_min, r);
  return 1e-4 * r_min;
}

// The fabric tensor's eigenvalues within 5 % of 1/3: an isotropic packing (docs/model.md 3).
void expect_isotropic(const Assembly& a) {
  for (double e : fabric_eigenvalues(a)) EXPECT_NEAR(e, 1.0 / 3, 0.05 / 3);
}

// The defaults are the paper's reference specimen (section 3.1): the 0.45 x 0.20 x 0.20 m box, 4 tets
// per width, about 8 630 DEs of mean radius 0.6 cm, radius ratio 3, compactness 0.60, Z = 12.
TEST(LabSpecimen, ReferenceBoxHasThePapersFigures) {
  const Case c;
  const Assembly a = build_specimen(c).assembly;
  EXPECT_GE(a.spheres.size(), 7500u);  // 9 384 measured (the jittered grid, seed 1)
  EXPECT_LE(a.spheres.size(), 9800u);
  EXPECT_NEAR(a.coordination_interior, 12, 0.05);
  // The surface DEs, about half of them, have fewer links, even with the linked skin (11.21 against
  // 10.62 with the bare one).
  EXPECT_LT(a.coordination, a.coordination_interior - 0.5);
  EXPECT_GE(a.compactness, 0.60);
  const auto [r_min, r_max] = std::minmax_element(a.spheres.radius.begin(), a.spheres.radius.end());
  EXPECT_NEAR(*r_max / *r_min, 3.0, 0.01);
  const double r_mean = std::accumulate(a.spheres.radius.begin(), a.spheres.radius.end(), 0.0) / a.spheres.size();
  EXPECT_NEAR(r_mean, 0.006, 0.0003);  // 0.592 cm measured
  expect_isotropic(a);  // 0.328-0.339 measured
  const double tol = tolerance(a);
  for (std::size_t i = 0; i < a.spheres.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(a.spheres.centre[i][k] - a.spheres.radius[i], -tol) << i;
      ASSERT_LE(a.spheres.centre[i][k] + a.spheres.radius[i], c.specimen.size[k] + tol) << i;
    }
}

TEST(LabSpecimen, CylinderPacksInsideItsRoundSurface) {
  Case c;
  c.specimen.shape = SpecimenShape::cylinder;
  c.specimen.diameter = 0.06;
  c.specimen.height = 0.12;
  c.specimen.tets_per_width = 3;
  c.specimen.platen_thickness = 0.01;
  const SpecimenBuild b = build_specimen(c);
  const Assembly& a = b.assembly;
  ASSERT_GT(a.spheres.size(), 100u);
  const double tol = tolerance(a);
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    const Vec3& p = a.spheres.centre[i];
    const double r = a.spheres.radius[i];
    ASSERT_LE(std::hypot(p.y, p.z) + r, 0.03 + tol) << i;
    ASSERT_GE(p.x - r, -tol) << i;
    ASSERT_LE(p.x + r, 0.12 + tol) << i;
    // Measured from the true surface (within its 3e-5 m chords; the tets' are 3 mm deep).
    if (std::isfinite(a.surface_distance[i])) {
      ASSERT_NEAR(a.surface_distance[i], std::min({0.03 - std::hypot(p.y, p.z), p.x, 0.12 - p.x}), 5e-5) << i;
    }
  }
  EXPECT_NEAR(a.coordination_interior, 12, 0.05);
  expect_isotropic(a);
  EXPECT_GE(a.compactness, 0.58);  // of the round volume; 0.615 (the target) at 4 tets per diameter on 0.16 m
  // The volume inside the true surface: the round one (the tets' is about 5 % less at 3 tets per
  // diameter), within the true surface's chords.
  EXPECT_NEAR(a.specimen_volume, std::numbers::pi * 0.03 * 0.03 * 0.12, 1e-3 * a.specimen_volume);
}

Case holed_plate() {
  Case c;
  c.specimen.shape = SpecimenShape::mesh;
  c.specimen.file = std::string(CDEM_SOURCE_DIR) + "/examples/specimen_holed_plate.geo";
  c.specimen.element_size = 0.03;  // the hole's circumference, 0.19 m, gets at least 5 facets
  c.specimen.platen_thickness = 0.02;
  return c;
}

void expect_inside_holed_plate(const Assembly& a) {
  ASSERT_GT(a.spheres.size(), 100u);
  const double tol = tolerance(a);
  const double hole = 0.03;  // radius, axis along z through (0.20, 0.10)
  const double r_mean = std::accumulate(a.spheres.radius.begin(), a.spheres.radius.end(), 0.0) / a.spheres.size();
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    const Vec3& p = a.spheres.centre[i];
    const double r = a.spheres.radius[i];
    const double size[3] = {0.40, 0.20, 0.10};
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(p[k] - r, -tol) << i;
      ASSERT_LE(p[k] + r, size[k] + tol) << i;
    }
    // Packed within the true surface: no sphere crosses the round hole by more than 5 % of the
    // mean radius (within the tets' chords they would, by up to a mean radius).
    const double from_axis = std::hypot(p.x - 0.20, p.y - 0.10);
    ASSERT_GE(from_axis - r, hole - 0.05 * r_mean) << "sphere " << i << " reaches into the opening";
  }
  EXPECT_NEAR(a.coordination_interior, 12, 0.05);
  expect_isotropic(a);
}

TEST(LabSpecimen, HoledPlateLeavesItsOpeningEmpty) {
  const Assembly a = build_specimen(holed_plate()).assembly;
  expect_inside_holed_plate(a);
  EXPECT_GE(a.compactness, 0.60);  // 0.641 measured
}

// specimen.target_compactness stops the densification once the DEs fill that fraction of the
// volume (0.641 without it): fewer DEs, the same guarantees.
TEST(LabSpecimen, TargetCompactnessStopsTheDensification) {
  Case c = holed_plate();
  c.specimen.target_compactness = 0.57;
  const SpecimenBuild b = build_specimen(c);
  expect_inside_holed_plate(b.assembly);
  ASSERT_EQ(b.packing_stages.back().name, "densify");
  EXPECT_LT(b.packing_stages[b.packing_stages.size() - 2].compactness, 0.57);  // before densification
  EXPECT_GE(b.assembly.compactness, 0.57);
  EXPECT_LT(b.assembly.compactness, 0.575);
}

}  // namespace
}  // namespace cdem
