// The law sweep adds each interaction's actions to the particles' sums in list order, onto what the
// sums held, whatever the threads and ranges: the bits of a one-thread pass that adds -F to a and F
// to b link after link. Each block is evaluated once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "laws/models.hpp"
#include "solver/law_sweep.hpp"

namespace cdem {
namespace {

// A list of m pairs among n particles: spatial (partners within `reach` of each other's number,
// sorted by (a, b), as the packing numbers them) or scattered (any pair, in any order).
InteractionList pairs(std::size_t n, std::size_t m, std::uint32_t reach, bool sorted, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> p;
  while (p.size() < m) {
    const auto a = static_cast<std::uint32_t>(rng() % n);
    const auto b = sorted ? static_cast<std::uint32_t>(std::min<std::uint64_t>(n - 1, a + 1 + rng() % reach))
                          : static_cast<std::uint32_t>(rng() % n);
    if (a != b) p.emplace_back(a, b);
  }
  if (sorted) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  }
  InteractionList list(layout_of<CohesiveMtlModel>());
  for (const auto& [a, b] : p) list.add_pair(a, b);
  return list;
}

// Interaction k's actions: values of every magnitude and sign, so that the order of the sums shows.
void actions_of(std::size_t k, Vec3& f, Vec3& ta, Vec3& tb) {
  std::mt19937_64 rng(k * 7919 + 1);
  auto v = [&rng] {
    auto x = [&rng] { return std::ldexp(static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5, static_cast<int>(rng() % 40) - 20); };
    return Vec3{x(), x(), x()};
  };
  f = v();
  ta = v();
  tb = v();
}

struct Sums {
  std::vector<Vec3> force, torque;
  explicit Sums(std::size_t n) : force(n), torque(n) {
    for (std::size_t i = 0; i < n; ++i) {  // what an earlier list left: not zero
      force[i] = {1.0 / (i + 3.0), -1.0 * i, 0.25};
      torque[i] = {0.5 * i, 1.0 / (i + 7.0), -3.0};
    }
  }
  ParticleSums view() { return {force.data(), torque.data()}; }
};

Sums one_thread_pass(const InteractionList& list, std::size_t n) {
  Sums s(n);
  for (std::size_t k = 0; k < list.size(); ++k) {
    Vec3 f, ta, tb;
    actions_of(k, f, ta, tb);
    s.force[list.a[k]] -= f;
    s.torque[list.a[k]] += ta;
    s.force[list.b[k]] += f;
    s.torque[list.b[k]] += tb;
  }
  return s;
}

// The sweep over `ranges` ranges, each with a thread, or from inside a parallel region where the
// runtime gives it a team of one (cut_short); counts each block's evaluations.
Sums swept(const InteractionList& list, std::size_t n, int ranges, bool cut_short, std::vector<int>& evaluations,
           LawEvents& events, LawSweep* plan_out = nullptr) {
  LawSweep sweep;
  sweep.plan(list, n, ranges);
  Sums s(n);
  evaluations.assign(link_blocks(list.size()), 0);
  const auto run = [&] {
    events = sweep.run(list, s.view(), [&](std::size_t j, ActionBlock& out, LawEvents& e) {
#pragma omp atomic
      ++evaluations[j];
      for (std::size_t k = j * kLanes; k < std::min(list.size(), (j + 1) * kLanes); ++k) {
        Vec3 f, ta, tb;
        actions_of(k, f, ta, tb);
        out.set(static_cast<int>(k % kLanes), f, ta, tb);
        e.tensile += 1;
      }
    });
  };
  if (cut_short) {
    const int levels = omp_get_max_active_levels();
    omp_set_max_active_levels(1);
#pragma omp parallel num_threads(2)
#pragma omp single
    run();
    omp_set_max_active_levels(levels);
  } else {
    run();
  }
  if (plan_out) *plan_out = sweep;
  return s;
}

bool same_bits(const std::vector<Vec3>& x, const std::vector<Vec3>& y) {
  return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(Vec3)) == 0;
}

TEST(LawSweep, SumsHaveTheBitsOfOneThreadInListOrder) {
  for (const bool sorted : {true, false}) {
    const std::size_t n = 3000;
    const InteractionList list = pairs(n, 17 * 1000 + 5, 40, sorted, sorted ? 5 : 6);
    if (!sorted) {
      ASSERT_NE(list.size() % kLanes, 0u) << "a partial last block";
    }
    const Sums reference = one_thread_pass(list, n);
    for (const int ranges : {1, 2, 3, 7}) {
      for (const bool cut_short : {false, true}) {
        std::vector<int> evaluations;
        LawEvents events;
        const Sums s = swept(list, n, ranges, cut_short, evaluations, events);
        const std::string at = (sorted ? "spatial" : "scattered") + std::string(" list, ranges ") +
                               std::to_string(ranges) + (cut_short ? ", a team of one" : "");
        EXPECT_TRUE(same_bits(s.force, reference.force)) << "forces, " << at;
        EXPECT_TRUE(same_bits(s.torque, reference.torque)) << "torques, " << at;
        EXPECT_EQ(*std::min_element(evaluations.begin(), evaluations.end()), 1) << at;
        EXPECT_EQ(*std::max_element(evaluations.begin(), evaluations.end()), 1) << at;
        EXPECT_EQ(events.tensile, list.size()) << at;
      }
    }
  }
}

// Lists of no block, a partial one and two, over more ranges than blocks.
TEST(LawSweep, ShortListsOverMoreRangesThanBlocks) {
  for (const std::size_t m : {0, 1, 5, 8, 13}) {
    const InteractionList list = pairs(12, m, 3, false, 20 + m);
    const Sums reference = one_thread_pass(list, 12);
    std::vector<int> evaluations;
    LawEvents events;
    LawSweep plan;
    const Sums s = swept(list, 12, 4, false, evaluations, events, &plan);
    EXPECT_TRUE(same_bits(s.force, reference.force)) << m << " interactions";
    EXPECT_TRUE(same_bits(s.torque, reference.torque)) << m << " interactions";
    EXPECT_EQ(static_cast<std::size_t>(std::count(evaluations.begin(), evaluations.end(), 1)), link_blocks(m));
    EXPECT_EQ(plan.ranges(), static_cast<int>(std::max<std::size_t>(1, link_blocks(m))));
    EXPECT_EQ(plan.requested_ranges(), 4);
  }
}

// Particles numbered along space leave few blocks to hold: none when no interaction crosses a cut.
TEST(LawSweep, OnlyBlocksNearACutAreHeld) {
  const std::size_t n = 4000;
  InteractionList halves(layout_of<CohesiveMtlModel>());
  for (std::uint32_t a = 0; a + 1 < n; ++a)  // two chains, 0..1999 and 2000..3999: 3998 links
    if (a + 1 != n / 2) halves.add_pair(a, a + 1);
  std::vector<int> evaluations;
  LawEvents events;
  LawSweep plan;
  swept(halves, n, 2, false, evaluations, events, &plan);
  EXPECT_EQ(plan.ranges(), 2);
  // Range 0 ends with link (2000, 2001): 2001 is the one particle on both sides, in blocks 249 and 250.
  EXPECT_EQ(plan.held_blocks(), 2u);
  EXPECT_EQ(plan.boundary_particles(), 1u);
  EXPECT_EQ(plan.slots(), 2u);  // 2001's two links

  const InteractionList spatial = pairs(n, 24000, 40, true, 9), scattered = pairs(n, 24000, 40, false, 9);
  LawSweep near, everywhere;
  swept(spatial, n, 2, false, evaluations, events, &near);
  swept(scattered, n, 2, false, evaluations, events, &everywhere);
  const std::size_t blocks = link_blocks(spatial.size());
  EXPECT_LT(near.held_blocks(), blocks / 20) << "spatial numbering";
  EXPECT_GT(everywhere.held_blocks(), blocks / 2) << "scattered numbering";
}

}  // namespace
}  // namespace cdem
