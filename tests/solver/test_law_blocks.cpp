// The eight-at-once path of the law phase computes exactly the scalar law, link by link: the
// same state transitions, and forces, moments and histories with the same bits, over random
// intact, damaged and plastic-rolling states, with broken links, contacts and links failing in
// this step mixed into the blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "core/lanes.hpp"
#include "laws/stiffness.hpp"
#include "solver/law_blocks.hpp"

namespace cdem {
namespace {

constexpr double kDt = 4e-7;

enum class Case { elastic, compression, secant, envelope, plastic_rolling, tensile_failure, shear_failure,
                  at_rest, broken, contact, count };

struct Links {
  Particles particles;
  InteractionList list;
  std::vector<Case> cases;
};

// The normal of link k at its particles' positions.
Vec3 normal_of(const Links& l, std::size_t k) {
  const Vec3 d = l.particles.position[2 * k + 1] - l.particles.position[2 * k];
  return d / norm(d);
}

// Link k joins particles 2k and 2k+1, so that every link has kinematics of its own.
Links random_links(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&rng](double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53); };
  auto unit = [&] {
    const Vec3 v{u(-1, 1), u(-1, 1), u(-1, 1)};
    return v / norm(v);
  };
  const Material m;
  const LawSettings s = law_settings(m);
  Links out;
  for (std::size_t k = 0; k < n; ++k) {
    const Case c = static_cast<Case>(rng() % static_cast<unsigned>(Case::count));
    const double ra = u(0.004, 0.008), rb = u(0.004, 0.008), d0 = ra + rb + u(0, 4e-4);
    const InteractionConstants con = interaction_constants(ra, rb, d0, m);
    const double de = s.tension_cutoff * con.interaction_area / con.normal_stiffness;  // delta_e
    const double dmax = (1 + s.softening) * de;
    InteractionHistory h;
    h.state = InteractionState::intact;
    double delta = u(-0.5, 0.9) * de;
    if (c == Case::compression) delta = -u(0, 3) * de;
    if (c == Case::secant || c == Case::envelope || c == Case::tensile_failure) {
      h.state = InteractionState::damaged;
      h.max_opening = u(1.05, 0.9 * (1 + s.softening)) * de;
      delta = c == Case::secant ? u(0.05, 0.95) * h.max_opening
                                : (c == Case::envelope ? u(h.max_opening, 0.99 * dmax) : u(1.0, 1.2) * dmax);
    }
    const Vec3 n_now = unit(), xa{u(-1, 1), u(-1, 1), u(-1, 1)};
    const double strength = con.interaction_area * s.cohesion;
    h.shear_force = tangential(unit(), n_now) * ((c == Case::shear_failure ? u(1.05, 1.5) : u(0, 0.8)) * strength);
    const double yield = con.plastic_moment / con.rolling_stiffness;
    // theta_e up to 1.5 yield in the plane, and the small normal part that the frame's turns leave it.
    h.elastic_rolling_angle = tangential(unit(), n_now) * u(0, 1.5) * yield + n_now * u(-0.1, 0.1) * yield;
    if (c == Case::plastic_rolling) h.elastic_rolling_angle = tangential(unit(), n_now) * 1.5 * yield;
    if (c == Case::broken) h.state = InteractionState::broken;
    if (c == Case::contact) h.state = InteractionState::contact;
    if (h.state == InteractionState::broken || h.state == InteractionState::contact) delta = -u(0, 2) * de;
    out.particles.add(xa, ra, 2400);
    out.particles.add(xa + (d0 + delta) * n_now, rb, 2400);
    for (std::size_t i = out.particles.size() - 2; i < out.particles.size(); ++i) {
      if (c == Case::at_rest) continue;  // n_old = n exactly
      out.particles.velocity[i] = 1e-3 * unit();
      out.particles.angular_velocity[i] = 0.1 * unit();
    }
    out.list.add<CohesiveMtlModel>(static_cast<std::uint32_t>(2 * k), static_cast<std::uint32_t>(2 * k + 1), {d0}, h);
    out.cases.push_back(c);
  }
  return out;
}

// The same bits (the build lets no compiler contraction round the two paths apart).
template <class T>
::testing::AssertionResult same(const T& x, const T& y, const std::string& what) {
  if (std::memcmp(&x, &y, sizeof(T)) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << " differs";
}

TEST(LawBlocks, EightAtOnceAgreesWithTheScalarLaw) {
  const Links start = random_links(8 * 400, 11);
  const LawSettings s = law_settings(Material{});
  Links lanes = start, scalar = start;
  LawEvents lane_events, scalar_events;
  std::size_t left = 0, yielding = 0, damaged_after = 0;
  for (std::size_t j = 0; j < link_blocks(start.list.size()); ++j) {
    ActionBlock lane_out, scalar_out;
    const unsigned to_scalar =
        CohesiveMtlModel::evaluate_lanes(block_pairs(lanes.list, j, lanes.particles, kDt), lanes.list.rows(j, lane_out), s);
    for (int i = 0; i < kLanes; ++i) {
      const std::size_t k = j * kLanes + i;
      const InteractionState before = start.list.history<CohesiveMtlModel>(k).state;
      LawEvents events;
      evaluate_scalar_law<CohesiveMtlModel>(scalar.list, k, scalar.particles, s, kDt, events, scalar_out);
      scalar_events.tensile += events.tensile;
      scalar_events.shear += events.shear;
      // The lanes leave exactly the other states and the links failing now to the scalar law.
      const bool cohesive = before == InteractionState::intact || before == InteractionState::damaged;
      EXPECT_EQ((to_scalar >> i & 1u) != 0, !cohesive || events.tensile + events.shear > 0) << "link " << k;
      if (to_scalar >> i & 1u) {
        ++left;
        evaluate_scalar_law<CohesiveMtlModel>(lanes.list, k, lanes.particles, s, kDt, lane_events, lane_out);
      }
      const InteractionHistory x = lanes.list.history<CohesiveMtlModel>(k), y = scalar.list.history<CohesiveMtlModel>(k);
      const std::string at = " of link " + std::to_string(k);
      EXPECT_EQ(x.state, y.state) << at;
      EXPECT_EQ(x.failure, y.failure) << at;
      EXPECT_TRUE(same(x.shear_force, y.shear_force, "shear force" + at));
      EXPECT_TRUE(same(x.elastic_rolling_angle, y.elastic_rolling_angle, "elastic rolling angle" + at));
      EXPECT_TRUE(same(x.max_opening, y.max_opening, "max opening" + at));
      EXPECT_TRUE(same(lane_out.force(i), scalar_out.force(i), "force" + at));
      EXPECT_TRUE(same(ActionBlock::at(lane_out.torque_a, i), ActionBlock::at(scalar_out.torque_a, i), "torque on a" + at));
      EXPECT_TRUE(same(ActionBlock::at(lane_out.torque_b, i), ActionBlock::at(scalar_out.torque_b, i), "torque on b" + at));
      const InteractionConstants con = start.list.constants<CohesiveMtlModel>(k, start.particles.radius, law_settings(Material{}));  // |Mr| = Mplas after a yield
      const double moment = con.rolling_stiffness * norm(tangential(y.elastic_rolling_angle, normal_of(start, k)));
      yielding += cohesive && y.state != InteractionState::broken && moment > (1 - 1e-9) * con.plastic_moment;
      damaged_after += y.state == InteractionState::damaged;
    }
  }
  EXPECT_EQ(lane_events.tensile, scalar_events.tensile);
  EXPECT_EQ(lane_events.shear, scalar_events.shear);
  // Every case must be present for the comparison to mean something.
  EXPECT_GT(scalar_events.tensile, 20u);
  EXPECT_GT(scalar_events.shear, 20u);
  EXPECT_GT(yielding, 100u) << "links whose rolling yields in this step";
  EXPECT_GT(damaged_after, 300u);
  EXPECT_LT(left, start.list.size() / 2) << "most links must take the eight-at-once path";
}

// A block of intact links at rest holds them all: nothing is left to the scalar law.
TEST(LawBlocks, HoldingLinksStayInTheLanes) {
  Links links = random_links(8 * 50, 3);
  for (std::size_t k = 0; k < links.list.size(); ++k) {
    InteractionHistory h;
    h.state = InteractionState::intact;
    links.list.set_history<CohesiveMtlModel>(k, h);
    const Vec3 xa = links.particles.position[2 * k], xb = links.particles.position[2 * k + 1];
    links.particles.position[2 * k + 1] = xa + links.list.stored<CohesiveMtlModel>(k).initial_distance * ((xb - xa) / norm(xb - xa));
  }
  const LawSettings s = law_settings(Material{});
  ActionBlock out;
  for (std::size_t j = 0; j < link_blocks(links.list.size()); ++j)
    EXPECT_EQ(CohesiveMtlModel::evaluate_lanes(block_pairs(links.list, j, links.particles, kDt), links.list.rows(j, out), s), 0u) << "block " << j;
}

}  // namespace
}  // namespace cdem
