// The packing's private geometry: mesh topology (edges, outward boundary faces), the domain
// (inside test, distance to the boundary, push-and-shrink, virtual spheres), the sphere grid,
// and the void and solid-fraction formulas.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "packing/domain.hpp"
#include "packing/spatial_grid.hpp"
#include "packing/void_volume.hpp"
#include "support/tet_box.hpp"

namespace cdem::packing {
namespace {

TEST(PackingMeshInfo, BoxTopology) {
  const Vec3 size{0.3, 0.2, 0.1};
  const TetMesh m = cdem::testing::box_tet_mesh(size, {3, 2, 1}, 0.1, 3);
  const MeshInfo info = analyse_mesh(m);
  EXPECT_NEAR(info.volume, size.x * size.y * size.z, 1e-15);
  // Each of the 2 (3*2 + 2*1 + 3*1) = 22 square cell faces on the boundary is two triangles.
  EXPECT_EQ(info.boundary.size(), 44u);
  // Outward and closed: sum of n dA vanishes; sum of (x.n) dA = 3 V (divergence theorem).
  Vec3 sum_n;
  double flux = 0;
  for (const BoundaryFace& f : info.boundary) {
    const Vec3 &a = m.nodes[f.nodes[0]], &b = m.nodes[f.nodes[1]], &c = m.nodes[f.nodes[2]];
    const Vec3 n2 = cross(b - a, c - a);  // twice the area times the unit normal
    sum_n += n2 * 0.5;
    flux += dot((a + b + c) / 3.0, n2) * 0.5;
  }
  EXPECT_NEAR(norm(sum_n), 0, 1e-15);
  EXPECT_NEAR(flux, 3 * info.volume, 1e-15);
  // Kuhn's split: per cell 3 axis edges, 3 face diagonals, 1 body diagonal in the bulk.
  EXPECT_GT(info.mean_edge, 0.1);
  EXPECT_LT(info.mean_edge, 0.1 * std::sqrt(3.0));
  for (std::size_t n = 0; n < m.nodes.size(); ++n) EXPECT_GT(info.node_shortest_edge[n], 0);
  EXPECT_TRUE(std::is_sorted(info.edges.begin(), info.edges.end()));
}

TEST(PackingMeshInfo, Refusals) {
  TetMesh m = cdem::testing::box_tet_mesh({1, 1, 1}, {1, 1, 1});
  EXPECT_THROW(analyse_mesh(TetMesh{}), InputError);
  std::swap(m.tets[0][0], m.tets[0][1]);  // negative volume
  EXPECT_THROW(analyse_mesh(m), InputError);
  m = cdem::testing::box_tet_mesh({1, 1, 1}, {1, 1, 1});
  m.tets[0][0] = 99;
  EXPECT_THROW(analyse_mesh(m), InputError);
}

class PackingDomain : public ::testing::Test {
 protected:
  PackingDomain() : mesh(cdem::testing::box_tet_mesh({0.1, 0.05, 0.05}, {4, 2, 2}, 0.1, 5)), info(analyse_mesh(mesh)),
      domain(mesh, info, 100 * info.mean_edge, 0.01) {}
  TetMesh mesh;
  MeshInfo info;
  Domain domain;
};

TEST_F(PackingDomain, InsideAndNearestBoundary) {
  EXPECT_TRUE(domain.contains({0.05, 0.025, 0.025}));
  EXPECT_TRUE(domain.contains({0.0, 0.01, 0.01}));  // on the boundary counts as inside
  EXPECT_FALSE(domain.contains({-0.001, 0.01, 0.01}));
  EXPECT_FALSE(domain.contains({0.05, 0.025, 0.0501}));
  EXPECT_FALSE(domain.contains({0.5, 0.5, 0.5}));  // outside the indexed box
  const auto near = domain.nearest_boundary({0.05, 0.004, 0.02}, 0.01);
  ASSERT_TRUE(near.has_value());
  EXPECT_NEAR(near->distance, 0.004, 1e-15);
  EXPECT_NEAR(near->point.y, 0, 1e-15);
  EXPECT_FALSE(domain.nearest_boundary({0.05, 0.025, 0.025}, 0.01).has_value());
}

TEST_F(PackingDomain, PushAndShrink) {
  Ball b{{0.05, 0.0, 0.02}, 0.004};  // centred on the face y = 0
  ASSERT_TRUE(domain.fit_inside(b, 0));
  EXPECT_NEAR(b.r, 0.002, 1e-15);  // half the overlap 0.004
  EXPECT_NEAR(b.c.y, 0.002, 1e-15);
  EXPECT_NEAR(b.c.x, 0.05, 1e-15);
  Ball corner{{0, 0, 0}, 0.004};  // three faces, one after the other: r/2, r/4, r/8
  ASSERT_TRUE(domain.fit_inside(corner, 1e-12));
  EXPECT_NEAR(corner.r, 0.0005, 1e-12);
  for (int d = 0; d < 3; ++d) EXPECT_GE(corner.c[d], corner.r - 1e-12);
  EXPECT_LE(norm(corner.c) + corner.r, 0.004 + 1e-12);  // inside the original sphere
  Ball inside{{0.05, 0.02, 0.02}, 0.004};
  ASSERT_TRUE(domain.fit_inside(inside, 0));
  EXPECT_EQ(inside.r, 0.004);  // untouched
  Ball out{{0.05, -0.001, 0.02}, 0.004};
  EXPECT_FALSE(domain.fit_inside(out, 0));
}

TEST_F(PackingDomain, VirtualSpheresOnePerPlane) {
  std::vector<VirtualNeighbour> v;
  domain.virtual_near({0.05, 0.002, 0.025}, 0.005, v);  // near y = 0 only, over several triangles
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].ball.r, domain.virtual_radius(), 0);
  EXPECT_NEAR(v[0].gap, 0.002, 5e-5);  // the sphere approximates the plane: rho^2 / 2R off
  EXPECT_LT(v[0].ball.c.y, -0.99 * domain.virtual_radius());
  domain.virtual_near({0.002, 0.003, 0.004}, 0.005, v);  // a corner: three planes, nearest first
  ASSERT_EQ(v.size(), 3u);
  EXPECT_LE(v[0].gap, v[1].gap);
  EXPECT_LE(v[1].gap, v[2].gap);
  EXPECT_NEAR(v[0].gap, 0.002, 5e-5);
}

TEST(PackingGrid, QueriesMatchBruteForce) {
  std::mt19937_64 rng(9);
  auto u = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  SphereGrid grid({0, 0, 0}, {1, 1, 1}, 0.1);
  for (int i = 0; i < 2000; ++i) grid.add({{u(), u(), u()}, 0.01 + 0.04 * u()});
  grid.add({{1.5, -0.2, 0.5}, 0.03});  // outside the box: kept in a border cell
  for (std::uint32_t id = 0; id < 2000; id += 3) grid.remove(id);
  for (std::uint32_t id = 1; id < 2000; id += 7)
    if (grid.alive(id)) grid.update(id, {Vec3{u(), u(), u()}, grid.ball(id).r * 0.5});
  EXPECT_EQ(grid.count(), 2001u - 667u);
  for (int q = 0; q < 200; ++q) {
    const Vec3 p = q == 0 ? Vec3{1.45, -0.15, 0.5} : Vec3{u(), u(), u()} * 1.2 - Vec3{0.1, 0.1, 0.1};
    const double reach = 0.1 * u();
    std::vector<std::uint32_t> got, want;
    grid.for_each_near(p, reach, [&](std::uint32_t id) { got.push_back(id); });
    for (std::uint32_t id = 0; id < grid.ids(); ++id)
      if (grid.alive(id) && norm(p - grid.ball(id).c) - grid.ball(id).r <= reach) want.push_back(id);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want);
    if (q == 0) {
      EXPECT_EQ(want.size(), 1u);
    }
    const Ball b{p, 0.02};
    bool brute = false;
    for (std::uint32_t id = 0; id < grid.ids(); ++id)
      brute = brute || (grid.alive(id) && gap(b, grid.ball(id)) < -1e-6);
    EXPECT_EQ(grid.overlaps(b, 1e-6), brute);
  }
  const SpherePacking p = grid.packing();
  EXPECT_EQ(p.size(), grid.count());
}

TEST(PackingVoid, SolidAngleAndVoidVolume) {
  // The corner of a cube: an eighth of the sphere.
  EXPECT_NEAR(solid_angle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), std::numbers::pi / 2, 1e-14);
  EXPECT_NEAR(solid_angle({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}), std::numbers::pi / 2, 1e-14);  // any order
  // A regular tetrahedron: each vertex sees 3 acos(1/3) - pi sr.
  const double s = 1 / (2 * std::sqrt(2.0));
  const Vec3 v[4] = {{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}};
  const double omega = 3 * std::acos(1.0 / 3.0) - std::numbers::pi;
  EXPECT_NEAR(solid_angle(v[0], v[1], v[2], v[3]), omega, 1e-14);
  const double r = 0.3, volume = 1 / (6 * std::sqrt(2.0));
  EXPECT_NEAR(void_volume({Ball{v[0], r}, Ball{v[1], r}, Ball{v[2], r}, Ball{v[3], r}}),
              volume - 4 * omega * r * r * r / 3, 1e-15);
  EXPECT_NEAR(void_volume({Ball{v[0], 0}, Ball{v[1], 0}, Ball{v[2], 0}, Ball{v[3], 0}}), volume, 1e-15);
}

TEST(PackingVoid, IntersectionVolume) {
  EXPECT_EQ(intersection_volume({{0, 0, 0}, 1}, {{2.5, 0, 0}, 1}), 0);
  EXPECT_NEAR(intersection_volume({{0, 0, 0}, 1}, {{1, 0, 0}, 1}), 5 * std::numbers::pi / 12, 1e-14);
  EXPECT_NEAR(intersection_volume({{0, 0, 0}, 2}, {{0.5, 0, 0}, 1}), ball_volume(1), 1e-14);
  // A small sphere half inside a large one: close to half its volume.
  EXPECT_NEAR(intersection_volume({{0, 0, 0}, 1000}, {{1000, 0, 0}, 1}) / ball_volume(1), 0.5, 1e-3);
}

}  // namespace
}  // namespace cdem::packing
