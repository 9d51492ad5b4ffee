// The sphere tangent to four spheres (docs/model.md 3, step 6) on cases with known answers, on random
// cases checked by distances, and with a huge "virtual" sphere standing for a plane.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "packing/tangent_sphere.hpp"

namespace cdem::packing {
namespace {

// A regular tetrahedron of edge a centred on c.
std::array<Vec3, 4> regular_tet(double a, const Vec3& c) {
  const double s = a / (2 * std::sqrt(2.0));  // vertices (+-s, +-s, +-s) with an even number of minus signs
  return {c + Vec3{s, s, s}, c + Vec3{s, -s, -s}, c + Vec3{-s, s, -s}, c + Vec3{-s, -s, s}};
}

TEST(TangentSphere, EqualSpheresOnARegularTetrahedron) {
  const double a = 0.01, rho = 0.004;
  const Vec3 c{0.3, -0.2, 0.1};
  const auto v = regular_tet(a, c);
  const TangentSolutions t = tangent_spheres({Ball{v[0], rho}, Ball{v[1], rho}, Ball{v[2], rho}, Ball{v[3], rho}});
  ASSERT_EQ(t.count, 1);  // equal spheres: the other root is negative
  const double circumradius = a * std::sqrt(6.0) / 4;
  EXPECT_NEAR(t.ball[0].r, circumradius - rho, 1e-15);
  EXPECT_NEAR(norm(t.ball[0].c - c), 0, 1e-15);
}

TEST(TangentSphere, SolveThreeByThree) {
  double a[3][3] = {{0, 2, 1}, {1, 0, 0}, {3, 1, 4}};  // needs pivoting: a[0][0] = 0
  double b0[3] = {2 * 2 + 3, 1, 3 + 2 + 4 * 3};        // x = (1, 2, 3)
  double b1[3] = {0, 0, 0};
  ASSERT_TRUE(solve3(a, b0, b1));
  EXPECT_NEAR(b0[0], 1, 1e-14);
  EXPECT_NEAR(b0[1], 2, 1e-14);
  EXPECT_NEAR(b0[2], 3, 1e-14);
  double s[3][3] = {{1, 2, 3}, {2, 4, 6}, {0, 1, 1}};  // rank 2
  double c0[3] = {1, 2, 3}, c1[3] = {0, 0, 0};
  EXPECT_FALSE(solve3(s, c0, c1));
}

TEST(TangentSphere, RandomCasesTouchAllFour) {
  std::mt19937_64 rng(42);
  auto u = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  int solved = 0, two = 0;
  for (int n = 0; n < 2000; ++n) {
    std::array<Ball, 4> s;
    for (Ball& b : s) b = {Vec3{u(), u(), u()} * 0.02, 0.002 + 0.004 * u()};
    const TangentSolutions t = tangent_spheres(s);
    for (int k = 0; k < t.count; ++k) {
      EXPECT_GT(t.ball[k].r, 0);
      for (const Ball& b : s) EXPECT_NEAR(norm(t.ball[k].c - b.c), t.ball[k].r + b.r, 1e-12) << "case " << n;
    }
    if (t.count == 2) {
      EXPECT_LE(t.ball[0].r, t.ball[1].r);
    }
    solved += t.count > 0;
    two += t.count == 2;
  }
  EXPECT_GT(solved, 1000);  // most random quadruples have an externally tangent sphere
  EXPECT_GT(two, 0);
}

TEST(TangentSphere, CoplanarCentresHaveNoSolution) {
  const std::array<Ball, 4> s{Ball{{0, 0, 0}, 1}, Ball{{3, 0, 0}, 1}, Ball{{0, 3, 0}, 1}, Ball{{3, 3, 0}, 1}};
  EXPECT_EQ(tangent_spheres(s).count, 0);
}

TEST(TangentSphere, HugeSphereActsAsAPlane) {
  // Three unit spheres resting on the plane z = 0, touching each other; the sphere resting on the
  // plane in their middle touching all three has radius 1/3. The plane is a sphere of radius 1e4
  // below it, as the virtual boundary spheres are.
  const double R = 1e4;
  const double d = 2 / std::sqrt(3.0);  // centroid to centre
  std::array<Ball, 4> s{Ball{{0, 0, -R}, R}, Ball{{d, 0, 1}, 1}, Ball{{-d / 2, 1, 1}, 1}, Ball{{-d / 2, -1, 1}, 1}};
  const TangentSolutions t = tangent_spheres(s);
  ASSERT_GE(t.count, 1);
  EXPECT_NEAR(t.ball[0].r, 1.0 / 3.0, 1e-4);
  EXPECT_NEAR(t.ball[0].c.z, 1.0 / 3.0, 1e-4);
  for (const Ball& b : s) EXPECT_NEAR(norm(t.ball[0].c - b.c), t.ball[0].r + b.r, 1e-9 * R);
}

}  // namespace
}  // namespace cdem::packing
