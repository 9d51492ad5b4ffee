// Four-contact placement (docs/model.md 3, step 6): the combinations, the neighbour order (virtual
// boundary spheres first), and each acceptance rule on configurations with known answers.
#include <cmath>

#include <gtest/gtest.h>

#include "packing/placement.hpp"
#include "support/tet_box.hpp"

namespace cdem::packing {
namespace {

TEST(PackingPlacement, CombinationsContainTheTwoNearest) {
  const auto c = contact_combinations(9, 15);
  ASSERT_EQ(c.size(), 15u);
  EXPECT_EQ(c.front(), (std::array<int, 4>{0, 1, 2, 3}));
  EXPECT_EQ(c[6], (std::array<int, 4>{0, 1, 3, 4}));  // (0,1,2,3..8) are the first six
  EXPECT_EQ(c.back(), (std::array<int, 4>{0, 1, 4, 8}));
  for (std::size_t k = 1; k < c.size(); ++k) EXPECT_LT(c[k - 1], c[k]);  // lexicographic
  EXPECT_EQ(contact_combinations(5, 15).size(), 3u);
  EXPECT_EQ(contact_combinations(4, 15).size(), 1u);
}

// A 0.2 m cube; four spheres of radius rho on a regular tetrahedron of edge a around its centre.
class PackingPlacementFixture : public ::testing::Test {
 protected:
  static constexpr double a = 0.02, rho = 0.008;
  PackingPlacementFixture()
      : mesh(cdem::testing::box_tet_mesh({0.2, 0.2, 0.2}, {2, 2, 2})), info(analyse_mesh(mesh)),
        domain(mesh, info, 100 * info.mean_edge, 0.02), grid({-0.02, -0.02, -0.02}, {0.22, 0.22, 0.22}, 0.02) {
    rules.rmin = 0.001;
    rules.rmax = 0.01;
    rules.tol = 1e-7;
    rules.gap_max = 0.001;
    rules.reach = 0.02;
    rules.virtual_first = 0.01;
  }
  void add_tet(const Vec3& c) {
    const double s = a / (2 * std::sqrt(2.0));
    for (const Vec3& v : {Vec3{s, s, s}, Vec3{s, -s, -s}, Vec3{-s, s, -s}, Vec3{-s, -s, s}}) grid.add({c + v, rho});
  }
  double inscribed() const { return a * std::sqrt(6.0) / 4 - rho; }

  TetMesh mesh;
  MeshInfo info;
  Domain domain;
  SphereGrid grid;
  PlacementRules rules;
  const Vec3 centre{0.1, 0.1, 0.1};
};

TEST_F(PackingPlacementFixture, FindsTheInscribedSphere) {
  add_tet(centre);
  Placer placer(grid, domain, rules);
  const auto b = placer.four_contact(centre + Vec3{0.001, 0, 0});  // any point near the void
  ASSERT_TRUE(b.has_value());
  EXPECT_NEAR(b->r, inscribed(), 1e-15);
  EXPECT_NEAR(norm(b->c - centre), 0, 1e-15);
  EXPECT_TRUE(placer.place(centre, false));
  EXPECT_EQ(grid.count(), 5u);
  // The void is full; a second try finds a sphere outside the tet, touching the new one.
  if (placer.place(centre, false)) {
    const Ball& n = grid.ball(5);
    EXPECT_GT(norm(n.c - centre), inscribed());
    for (std::uint32_t id = 0; id < 5; ++id) EXPECT_GE(gap(n, grid.ball(id)), -rules.tol);
  }
}

TEST_F(PackingPlacementFixture, RadiusRule) {
  add_tet(centre);
  rules.rmax = 0.99 * inscribed();
  Placer placer(grid, domain, rules);
  EXPECT_FALSE(placer.four_contact(centre).has_value());
  EXPECT_GE(placer.counters.verdicts[static_cast<int>(Verdict::radius)], 1u);
  rules.rmax = 0.01;
  rules.rmin = 1.01 * inscribed();
  Placer strict(grid, domain, rules);
  EXPECT_FALSE(strict.four_contact(centre).has_value());
}

TEST_F(PackingPlacementFixture, OverlapTouchAndGapRules) {
  add_tet(centre);
  Placer placer(grid, domain, rules);
  std::vector<Neighbour> near;
  placer.neighbours(centre, near);
  ASSERT_EQ(near.size(), 4u);
  const std::array<const Neighbour*, 4> four{&near[0], &near[1], &near[2], &near[3]};
  Ball b{centre, inscribed()};
  EXPECT_EQ(placer.check(b, four), Verdict::accepted);
  Ball small{centre, inscribed() - 1e-4};  // fits, but touches none of the four
  EXPECT_EQ(placer.check(small, four), Verdict::no_touch);
  Ball big{centre, inscribed() + 2 * rules.tol};  // overlaps all four by more than the tolerance
  EXPECT_EQ(placer.check(big, four), Verdict::overlap);
  Ball within{centre, inscribed() + 0.5 * rules.tol};  // overlaps within the tolerance
  EXPECT_EQ(placer.check(within, four), Verdict::accepted);
  grid.add({centre + Vec3{inscribed() + 0.0005, 0, 0}, 0.001});  // a fifth sphere cuts into it
  std::vector<Neighbour> again;
  placer.neighbours(centre, again);  // check() sees the spheres of the last neighbours() query
  EXPECT_EQ(again.size(), 5u);
  EXPECT_EQ(placer.check(b, four), Verdict::overlap);
  Ball far{centre + Vec3{0.03, 0, 0}, 0.002};  // beyond the gathered spheres: the grid answers
  EXPECT_EQ(placer.check(far, four), Verdict::no_touch);
}

TEST_F(PackingPlacementFixture, GapMaxRule) {
  add_tet(centre);
  rules.gap_max = 0;  // gaps in (0, tol] count as touching, but all four exceed gap_max
  Placer placer(grid, domain, rules);
  std::vector<Neighbour> near;
  placer.neighbours(centre, near);
  const std::array<const Neighbour*, 4> four{&near[0], &near[1], &near[2], &near[3]};
  Ball b{centre, inscribed() - 0.5 * rules.tol};
  EXPECT_EQ(placer.check(b, four), Verdict::too_far);
}

TEST_F(PackingPlacementFixture, CentreOutsideTheDomainIsRejected) {
  const Vec3 c{-0.002, 0.1, 0.1};  // the void's centre is outside the face x = 0
  add_tet(c);
  Placer placer(grid, domain, rules);
  std::vector<Neighbour> near;
  placer.neighbours(centre, near);  // a query far from the boundary: no virtual sphere in play
  std::vector<Neighbour> tet;
  for (std::uint32_t id = 0; id < 4; ++id) tet.push_back({grid.ball(id), 0, id, false});
  const std::array<const Neighbour*, 4> four{&tet[0], &tet[1], &tet[2], &tet[3]};
  Ball b{c, inscribed()};
  EXPECT_EQ(placer.check(b, four), Verdict::outside);
}

TEST_F(PackingPlacementFixture, VirtualSpheresComeFirstAndTheFitIsExact) {
  // Three spheres resting on the face y = 0, touching each other, far from the face centroids:
  // the sphere resting on the plane between them has radius rho / 3.
  const double d = 2 * rho / std::sqrt(3.0);
  const Vec3 q{0.043, 0, 0.061};
  const Vec3 at[3] = {q + Vec3{d, rho, 0}, q + Vec3{-d / 2, rho, rho}, q + Vec3{-d / 2, rho, -rho}};
  for (const Vec3& p : at) grid.add({p, rho});
  Placer placer(grid, domain, rules);
  std::vector<Neighbour> near;
  const Vec3 p = q + Vec3{0, 0.001, 0};
  placer.neighbours(p, near);
  ASSERT_EQ(near.size(), 4u);
  EXPECT_TRUE(near[0].is_virtual);  // nearer than the real ones, and first anyway
  EXPECT_FALSE(near[1].is_virtual);
  const auto b = placer.four_contact(p);
  ASSERT_TRUE(b.has_value());
  EXPECT_NEAR(b->r, rho / 3, 1e-5);   // the virtual sphere is almost the plane
  EXPECT_NEAR(b->c.y - b->r, 0, 1e-15);  // and the fit makes it touch the plane exactly
  for (const Vec3& c : at) EXPECT_GE(norm(b->c - c) - b->r - rho, -rules.tol);
}

TEST_F(PackingPlacementFixture, GrowTouchesTheNearest) {
  add_tet(centre);
  Placer placer(grid, domain, rules);
  const Vec3 p = centre + Vec3{0.001, 0, 0};
  const auto b = placer.grow(p);
  ASSERT_TRUE(b.has_value());
  double nearest = 1;
  for (std::uint32_t id = 0; id < 4; ++id) nearest = std::min(nearest, gap({p, 0}, grid.ball(id)));
  EXPECT_NEAR(b->r, nearest, 1e-15);
  EXPECT_EQ(placer.grow({0.1, 0.1, 0.003})->r, 0.003);  // the boundary is a neighbour too
  EXPECT_EQ(placer.grow({0.1, 0.05, 0.05})->r, rules.rmax);  // clamped at rmax in open space
  EXPECT_FALSE(placer.grow({0.1, 0.1, 0.0005}).has_value());  // below rmin
  EXPECT_FALSE(placer.grow({0.1, 0.1, -0.01}).has_value());   // outside
}

}  // namespace
}  // namespace cdem::packing
