// The particle arrays keep no mass or inertia: both follow from the radius and the one density
// (m = rho 4/3 pi R^3, I = 2/5 m R^2 for a solid sphere), times the quasi-static inertia scale.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/particles.hpp"

namespace cdem {
namespace {

TEST(Particles, MassAndInertiaFollowFromTheRadius) {
  Particles p;
  p.add({0, 0, 0}, 0.004, 2500);
  p.add({1, 0, 0}, 0.008, 2500, 2);
  const double m_small = 2500 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.004, 3);
  EXPECT_NEAR(p.mass(0), m_small, 1e-14 * m_small);
  EXPECT_NEAR(p.mass(1), 8 * m_small, 8e-14 * m_small) << "twice the radius, eight times the mass";
  EXPECT_NEAR(p.inertia(1), 0.4 * p.mass(1) * 0.008 * 0.008, 1e-14 * p.inertia(1));
  const double before = p.inertia(1);
  p.rotational_inertia_scale = 1e4;
  EXPECT_NEAR(p.inertia(1), 1e4 * before, 1e-14 * 1e4 * before);
  EXPECT_NEAR(p.mass(1), 8 * m_small, 8e-14 * m_small);  // the mass is not scaled
}

TEST(Particles, OneDensityOnly) {
  Particles p;
  p.add({0, 0, 0}, 0.004, 2500);
  EXPECT_THROW(p.add({1, 0, 0}, 0.004, 2400), std::invalid_argument);
  EXPECT_EQ(p.size(), 1u);
}

}  // namespace
}  // namespace cdem
