// Closed triangulated surfaces (geometry/surface_mesh.hpp, surface_tree.hpp): outward orientation
// whatever the input's, cavities included; the signed distance against the analytic answer for a
// triangulated round cylinder and, at a sharp edge where a face's own normal gives the wrong sign,
// for a wedge; the refusal of an open surface.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "geometry/surface_tree.hpp"
#include "io/yaml_test_files.hpp"
#include "support/tet_box.hpp"

namespace cdem {
namespace {

// A cylinder of radius r along z from 0 to h: n nodes around, `rows` rows of quads along the
// axis, a fan on each end; every other triangle flipped, so that orient_outward has work to do.
SurfaceMesh scrambled_cylinder(double r, double h, int n, int rows) {
  SurfaceMesh s;
  for (int k = 0; k <= rows; ++k)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      s.nodes.push_back({r * std::cos(a), r * std::sin(a), h * k / rows});
    }
  const auto at = [n](int k, int i) { return static_cast<std::uint32_t>(k * n + (i % n)); };
  const auto bottom = static_cast<std::uint32_t>(s.nodes.size()), top = bottom + 1;
  s.nodes.push_back({0, 0, 0});
  s.nodes.push_back({0, 0, h});
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < rows; ++k) {
      s.triangles.push_back({at(k, i), at(k, i + 1), at(k + 1, i + 1)});
      s.triangles.push_back({at(k, i), at(k + 1, i + 1), at(k + 1, i)});
    }
    s.triangles.push_back({bottom, at(0, i + 1), at(0, i)});
    s.triangles.push_back({top, at(rows, i), at(rows, i + 1)});
  }
  for (std::size_t t = 0; t < s.triangles.size(); t += 2) std::swap(s.triangles[t][1], s.triangles[t][2]);
  return s;
}

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

TEST(SurfaceMesh, OrientsOutwardAndEnclosesThePrismsVolume) {
  SurfaceMesh s = scrambled_cylinder(0.05, 0.1, 48, 6);
  orient_outward(s, "test");
  const double prism = 0.5 * 48 * 0.05 * 0.05 * std::sin(2 * std::numbers::pi / 48) * 0.1;  // the 48-gon's
  EXPECT_NEAR(enclosed_volume(s), prism, 1e-12 * prism);
  EXPECT_NEAR(winding_number(s, {0.01, 0.02, 0.05}), 1, 1e-9);
  EXPECT_NEAR(winding_number(s, {0.06, 0.0, 0.05}), 0, 1e-9);
  EXPECT_NEAR(winding_number(s, {0.0, 0.0, 0.11}), 0, 1e-9);
}

// A cube with a cubic cavity: the cavity's boundary must point into the cavity (out of the solid).
TEST(SurfaceMesh, ACavityPointsIntoItself) {
  const TetMesh outer = testing::box_tet_mesh({1, 1, 1}, {2, 2, 2});
  const TetMesh inner = testing::box_tet_mesh({0.4, 0.4, 0.4}, {1, 1, 1});
  SurfaceMesh s = boundary_surface(inner);  // first, so that its piece is oriented first
  for (Vec3& p : s.nodes) p += Vec3{0.3, 0.3, 0.3};
  const auto offset = static_cast<std::uint32_t>(s.nodes.size());
  const SurfaceMesh o = boundary_surface(outer);
  s.nodes.insert(s.nodes.end(), o.nodes.begin(), o.nodes.end());
  for (auto t : o.triangles) s.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  orient_outward(s, "test");
  EXPECT_NEAR(enclosed_volume(s), 1 - 0.064, 1e-12);
  const SurfaceTree tree(s, "test");
  EXPECT_TRUE(tree.inside({0.1, 0.5, 0.5}));
  EXPECT_FALSE(tree.inside({0.5, 0.5, 0.5}));  // in the cavity
  EXPECT_NEAR(tree.nearest({0.5, 0.5, 0.5}, 1)->distance, 0.2, 1e-12);
  EXPECT_NEAR(tree.nearest({0.2, 0.5, 0.5}, 1)->distance, -0.1, 1e-12);
}

TEST(SurfaceMesh, RefusesAnOpenSurface) {
  SurfaceMesh s = scrambled_cylinder(0.05, 0.1, 16, 2);
  s.triangles.pop_back();
  EXPECT_CONTAINS(test::input_error([&] { orient_outward(s, "the part"); }),
                  "the part: the surface triangulation is not closed");
  EXPECT_THROW(SurfaceTree(s, "the part"), InputError);
}

// Against the round cylinder: the facets lie within the sagitta r (1 - cos(pi / n)) inside it, so
// points farther than that from the round surface get its sign, and its distance within it.
TEST(SurfaceTree, SignedDistanceMatchesTheRoundCylinder) {
  const double r = 0.05, h = 0.1;
  const int n = 64;
  SurfaceMesh s = scrambled_cylinder(r, h, n, 8);
  orient_outward(s, "test");
  const SurfaceTree tree(s, "test");
  const double sagitta = r * (1 - std::cos(std::numbers::pi / n));
  // The exact signed distance to the solid cylinder (negative inside).
  const auto exact = [&](const Vec3& p) {
    const double radial = std::hypot(p.x, p.y) - r, axial = std::max(-p.z, p.z - h);
    if (radial <= 0 && axial <= 0) return std::max(radial, axial);
    return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
  };
  std::mt19937_64 rng(3);
  int near_rim = 0;
  for (int q = 0; q < 4000; ++q) {
    Vec3 p{(2 * uniform(rng) - 1) * 1.3 * r, (2 * uniform(rng) - 1) * 1.3 * r, (1.6 * uniform(rng) - 0.3) * h};
    if (q % 2 == 0) {  // half of them close to a rim (the sharp edges where the round surface meets an end)
      const double a = 2 * std::numbers::pi * uniform(rng), e = (2 * uniform(rng) - 1) * 0.1 * r;
      const double z = uniform(rng) < 0.5 ? 0 : h;
      p = Vec3{(r + e) * std::cos(a), (r + e) * std::sin(a), z + (2 * uniform(rng) - 1) * 0.1 * r};
    }
    const double d = exact(p);
    if (std::abs(d) <= 2 * sagitta) continue;  // between the facets and the round surface
    const auto got = tree.nearest(p, 1);
    ASSERT_TRUE(got.has_value());
    ASSERT_EQ(got->distance > 0, d > 0) << "(" << p.x << ", " << p.y << ", " << p.z << ") at " << d;
    ASSERT_NEAR(got->distance, d, 1.01 * sagitta) << q;
    EXPECT_EQ(tree.inside(p), d < 0);
    near_rim += q % 2 == 0;
  }
  EXPECT_GT(near_rim, 1000);
  EXPECT_FALSE(tree.nearest({0, 0, 0.05}, 0.04).has_value());  // 0.05 from the surface: beyond the reach
}

// A wedge with a 20 degree edge along y: outside it, near the edge, the nearest point is on the
// edge and the direction to p may make an obtuse angle with one of the two faces' normals (they
// are 160 degrees apart): the pseudo-normal gives the right sign where that face's normal would not.
TEST(SurfaceTree, SignIsRightNearASharpEdge) {
  const double angle = 20 * std::numbers::pi / 180, L = 1;
  const Vec3 tip{L * std::cos(angle), 0, L * std::sin(angle)};  // the edge runs along y through x = z = 0
  SurfaceMesh s;
  s.nodes = {{0, 0, 0}, {L, 0, 0}, tip, {0, 1, 0}, {L, 1, 0}, tip + Vec3{0, 1, 0}};
  s.triangles = {{0, 1, 2}, {3, 5, 4},                 // the two ends
                 {0, 3, 4}, {0, 4, 1},                 // the face z = 0
                 {0, 2, 5}, {0, 5, 3},                 // the face through the edge at 20 degrees
                 {1, 4, 5}, {1, 5, 2}};                // the back
  orient_outward(s, "test");
  ASSERT_GT(enclosed_volume(s), 0);
  const SurfaceTree tree(s, "test");
  const Vec3 n_low{0, 0, -1}, n_high{-std::sin(angle), 0, std::cos(angle)};  // the two faces' outward normals
  for (double t : {0.02, 0.5, 0.98}) {  // p - q from almost n_low to almost n_high
    const Vec3 dir = (n_low * (1 - t) + n_high * t) / norm(n_low * (1 - t) + n_high * t);
    const Vec3 p = Vec3{0, 0.5, 0} + dir * 1e-3;
    const auto got = tree.nearest(p, 1);
    ASSERT_TRUE(got.has_value());
    EXPECT_NEAR(norm(got->point - Vec3{0, 0.5, 0}), 0, 1e-12);  // on the edge
    EXPECT_NEAR(got->distance, 1e-3, 1e-15) << t;               // outside
    // The test has teeth: off the bisector, one face's own normal gives the wrong sign.
    if (t != 0.5) {
      EXPECT_LT(std::min(dot(p - got->point, n_low), dot(p - got->point, n_high)), 0);
    }
  }
  // Inside, just below the upper face and just above the lower one.
  EXPECT_LT(tree.nearest({0.5, 0.5, 0.5 * std::tan(angle) - 1e-4}, 1)->distance, 0);
  EXPECT_LT(tree.nearest({0.5, 0.5, 1e-4}, 1)->distance, 0);
}

}  // namespace
}  // namespace cdem
