// The packing within the true surface of a curved specimen (geometry/cad_surface.hpp): the domain
// is the solid inside the round surface, not the tets' chords; the push-and-shrink brings back a
// sphere centred a little outside; and no sphere crosses the analytic surface (a hole's circle, a
// cylinder's round surface, the flat faces) by more than 5 % of the mean radius, where the faceted
// packing of a hole crosses it by about a mean radius. The old guarantees hold.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/pair_search.hpp"
#include "geometry/mesher.hpp"
#include "packing/domain.hpp"
#include "packing/jerier.hpp"

namespace cdem {
namespace {

SpecimenConfig small_cylinder() {  // axis x from 0 to 0.12, radius 0.03
  SpecimenConfig s;
  s.shape = SpecimenShape::cylinder;
  s.diameter = 0.06;
  s.height = 0.12;
  s.tets_per_width = 3;
  return s;
}

SpecimenConfig holed_plate() {  // 0.40 x 0.20 x 0.10 m, a hole of radius 0.03 along z through (0.20, 0.10)
  SpecimenConfig s;
  s.shape = SpecimenShape::mesh;
  s.file = std::string(CDEM_SOURCE_DIR) + "/examples/specimen_holed_plate.geo";
  s.element_size = 0.03;
  return s;
}

// The distance from a point inside the solid to its analytic surface (negative outside).
double cylinder_depth(const Vec3& p) { return std::min({0.03 - std::hypot(p.y, p.z), p.x, 0.12 - p.x}); }
double plate_depth(const Vec3& p) {
  return std::min({std::hypot(p.x - 0.20, p.y - 0.10) - 0.03, p.x, 0.40 - p.x, p.y, 0.20 - p.y, p.z, 0.10 - p.z});
}

struct Crossing {
  std::size_t count = 0;  // spheres crossing by more than 5 % of the mean radius
  double largest = 0;     // in mean radii
};

Crossing crossing(const SpherePacking& p, double (*depth)(const Vec3&)) {
  double mean = 0;
  for (double r : p.radius) mean += r / static_cast<double>(p.size());
  Crossing c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double by = (p.radius[i] - depth(p.centre[i])) / mean;
    c.count += by > 0.05;
    c.largest = std::max(c.largest, by);
  }
  return c;
}

// The specimens' default target (io/case.hpp): the densification stops there, as in cdem pack.
JerierOptions options() {
  JerierOptions o;
  o.target_volume_compactness = 0.615;
  return o;
}

// Radii in [rmin, rmax], no two spheres overlapping by more than 1e-4 rmin.
void expect_the_old_guarantees(const SpherePacking& p, const PackingStats& s) {
  for (double r : p.radius) {
    ASSERT_GE(r, s.rmin * (1 - 1e-12));
    ASSERT_LE(r, s.rmax * (1 + 1e-12));
  }
  const double tol = 1e-4 * s.rmin;
  for (const SpherePair& q : sphere_pairs_within(p.centre, p.radius, 1.0, 0))
    ASSERT_GE(q.distance - p.radius[q.a] - p.radius[q.b], -tol) << q.a << " " << q.b;
}

TEST(TrueSurface, DomainIsTheRoundSolid) {
  const MeshedGeometry g = mesh_specimen_geometry(small_cylinder());
  const packing::MeshInfo info = packing::analyse_mesh(g.mesh);
  const packing::Domain faceted(g.mesh, info, 100 * info.mean_edge, 0.005);
  const packing::Domain round(g.mesh, info, 100 * info.mean_edge, 0.005, g.true_surface);
  // Between a chord of the tets and the round surface: in the solid, not in the tets.
  double radius_of_a_chord = 0.03;  // the least distance to the axis of the tets' boundary points
  for (const auto& f : info.boundary) {
    const Vec3 c = (g.mesh.nodes[f.nodes[0]] + g.mesh.nodes[f.nodes[1]] + g.mesh.nodes[f.nodes[2]]) / 3.0;
    if (c.x > 0.01 && c.x < 0.11) radius_of_a_chord = std::min(radius_of_a_chord, std::hypot(c.y, c.z));
  }
  ASSERT_LT(radius_of_a_chord, 0.029);  // 3 tets per diameter: deep chords
  int between = 0;
  for (int i = 0; i < 360; ++i) {
    const double a = 2 * std::numbers::pi * i / 360, rho = 0.0299;
    const Vec3 p{0.06, rho * std::cos(a), rho * std::sin(a)};
    EXPECT_TRUE(round.contains(p)) << i;
    between += !faceted.contains(p);
    EXPECT_FALSE(round.contains(Vec3{0.06, 0.0301 * std::cos(a), 0.0301 * std::sin(a)})) << i;
  }
  EXPECT_GT(between, 100);
  EXPECT_TRUE(round.contains({0.06, 0, 0}));
  EXPECT_FALSE(round.contains({-0.001, 0, 0}));
  EXPECT_NEAR(round.nearest_boundary({0.06, 0.02, 0}, 0.02)->distance, 0.01, 2e-5);
}

TEST(TrueSurface, PushAndShrinkAgainstTheRoundSurface) {
  const MeshedGeometry g = mesh_specimen_geometry(small_cylinder());
  const packing::MeshInfo info = packing::analyse_mesh(g.mesh);
  const packing::Domain round(g.mesh, info, 100 * info.mean_edge, 0.005, g.true_surface);
  const double deviation = 2e-5;  // the true surface's, about 1e-3 of the mean edge
  for (const double rho : {0.025, 0.03, 0.031}) {  // the centre inside, on, and 1 mm outside the surface
    packing::Ball b{{0.06, rho, 0}, 0.006};
    const packing::Ball before = b;
    ASSERT_TRUE(round.fit_inside(b, 1e-9)) << rho;
    const double excess = before.r - (0.03 - rho);  // by which it crossed
    EXPECT_NEAR(b.r, before.r - excess / 2, deviation) << rho;
    EXPECT_NEAR(std::hypot(b.c.y, b.c.z) + b.r, 0.03, deviation) << rho;  // touching
    EXPECT_LE(norm(b.c - before.c) + b.r, before.r + 1e-12) << rho;     // inside the sphere it was
  }
  packing::Ball out{{0.06, 0.037, 0}, 0.006};  // outside by more than its radius
  EXPECT_FALSE(round.fit_inside(out, 1e-9));
}

// Packs the geometry within its true surface: no sphere crosses the analytic surface by more
// than 5 % of the mean radius, and the old guarantees hold.
PackingStats expect_packed_within(const MeshedGeometry& g, double (*depth)(const Vec3&), std::size_t at_least) {
  PackingStats stats;
  const SpherePacking p = jerier_packing(g.mesh, g.true_surface, options(), &stats);
  EXPECT_GT(p.size(), at_least);
  const Crossing c = crossing(p, depth);
  EXPECT_EQ(c.count, 0u) << "largest crossing " << c.largest << " mean radii";
  expect_the_old_guarantees(p, stats);
  return stats;
}

TEST(TrueSurface, CylinderPacksWithinItsRoundSurface) {
  const PackingStats stats = expect_packed_within(mesh_specimen_geometry(small_cylinder()), cylinder_depth, 500);
  EXPECT_NEAR(stats.mesh_volume, std::numbers::pi * 0.03 * 0.03 * 0.12, 1e-3 * stats.mesh_volume);
}

TEST(TrueSurface, HoledPlateLeavesTheRoundHoleEmpty) {
  const MeshedGeometry g = mesh_specimen_geometry(holed_plate());
  expect_packed_within(g, plate_depth, 1000);
  // Packed against the tets' chords instead, spheres cross the round hole by most of a radius.
  const Crossing faceted = crossing(jerier_packing(g.mesh, options()), plate_depth);
  EXPECT_GT(faceted.count, 20u);
  EXPECT_GT(faceted.largest, 0.5);
}

}  // namespace
}  // namespace cdem
