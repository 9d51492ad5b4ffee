// A simulation shared by ranks (solver/domain.hpp) is the one-rank simulation, bit for bit: every
// particle, every interaction's history, the failure and contact counts, the platen forces and the
// energies, whatever the rank count. The ranks here are threads of one process (support/thread_ranks.hpp);
// tests/app/mpi_test.sh runs the same over mpirun.
#include "solver/domain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>

#include "core/error.hpp"
#include "core/floating_point.hpp"
#include "support/crushed_prism.hpp"
#include "support/same_state.hpp"
#include "support/thread_ranks.hpp"

namespace cdem {
namespace {

// The box of each rank's particles: lo, hi per axis.
struct Box {
  Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
};
std::vector<Box> boxes_of(const std::vector<Vec3>& x, const std::vector<std::uint16_t>& owner, int ranks) {
  std::vector<Box> b(static_cast<std::size_t>(ranks));
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      b[owner[i]].lo[d] = std::min(b[owner[i]].lo[d], x[i][d]);
      b[owner[i]].hi[d] = std::max(b[owner[i]].hi[d], x[i][d]);
    }
  return b;
}

std::vector<Vec3> grid(int nx, int ny, int nz, double h) {
  std::vector<Vec3> x;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) x.push_back({h * i + 1e-4 * ((7 * j + k) % 5), h * j, h * k});
  return x;
}

// Any rank count: the parts hold n / K particles within one, and any two parts lie on either side
// of a plane (their boxes touch at most: particles at the same coordinate as the cut are split by
// index).
TEST(Bisection, BalancesTheCountInDisjointBoxes) {
  const std::vector<Vec3> x = grid(20, 12, 5, 0.01);
  for (int ranks : {2, 3, 4, 5, 7, 8}) {
    const Bisection parts(x, ranks, 1);
    std::vector<int> count(static_cast<std::size_t>(ranks), 0);
    for (std::uint16_t r : parts.owner()) ++count[r];
    EXPECT_LE(*std::max_element(count.begin(), count.end()) - *std::min_element(count.begin(), count.end()), 1) << ranks;
    const std::vector<Box> b = boxes_of(x, parts.owner(), ranks);
    for (int r = 0; r < ranks; ++r)
      for (int s = r + 1; s < ranks; ++s) {
        bool apart = false;
        for (int d = 0; d < 3; ++d) apart |= b[r].hi[d] <= b[s].lo[d] || b[s].hi[d] <= b[r].lo[d];
        EXPECT_TRUE(apart) << ranks << " ranks: parts " << r << " and " << s << " overlap";
      }
  }
}

// The cuts go across the longest side of what they split: a long bar is cut in slabs; a square
// plate in four is cut across x, then each half across y (its longest side then).
TEST(Bisection, CutsAcrossTheLongestSide) {
  const std::vector<Vec3> bar = grid(60, 4, 4, 0.01);
  const Bisection slabs(bar, 3, 1);
  const std::vector<Box> s = boxes_of(bar, slabs.owner(), 3);
  EXPECT_LT(s[0].hi.x, s[1].lo.x);
  EXPECT_LT(s[1].hi.x, s[2].lo.x);
  const std::vector<Vec3> plate = grid(16, 16, 2, 0.01);
  const Bisection quarters(plate, 4, 1);
  const std::vector<Box> q = boxes_of(plate, quarters.owner(), 4);
  EXPECT_LT(q[1].hi.x, q[2].lo.x);  // the first cut: ranks 0-1 below x, 2-3 above
  EXPECT_LT(q[0].hi.y, q[1].lo.y);  // then y in each half
  EXPECT_LT(q[2].hi.y, q[3].lo.y);
}

// rank_at finds each particle's own part where the bisection put it, from any current rank but
// on a plane; a particle carried into another part is found there.
TEST(Bisection, RankAtFindsThePartThatHoldsAPoint) {
  const std::vector<Vec3> x = grid(16, 16, 2, 0.01);
  const Bisection parts(x, 4, 1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(parts.rank_at(x[i], parts.owner()[i]), parts.owner()[i]) << i;
    EXPECT_EQ(parts.rank_at(x[i], (parts.owner()[i] + 1) % 4), parts.owner()[i]) << i;
  }
  const std::vector<Box> b = boxes_of(x, parts.owner(), 4);
  for (int r = 0; r < 4; ++r) {
    const Vec3 centre = 0.5 * (b[r].lo + b[r].hi);
    for (int from = 0; from < 4; ++from) EXPECT_EQ(parts.rank_at(centre, from), r) << r << " from " << from;
  }
  EXPECT_EQ(Bisection().rank_at({1, 2, 3}, 0), 0);  // one rank
}

TEST(Bisection, RefusesMoreRanksThanTheParticlesAllow) {
  const std::vector<Vec3> x(100, Vec3{});
  EXPECT_NO_THROW(Bisection(x, 1));
  try {
    Bisection(x, 2, 64);
    FAIL() << "2 ranks of 64 particles from 100";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 1 ranks"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Bisection(x, 101, 0), InputError);  // at least one particle a rank, whatever is asked
}

// What the specimen's figures read after n steps, on any rank.
struct Figures {
  SimulationSnapshot state;
  Vec3 low_platen_force;
  double elastic = 0, dissipated = 0, kinetic = 0;
  std::size_t contacts = 0, links = 0;
  std::vector<double> damage;
  std::uint64_t migrations = 0;  // particles that changed rank
};

Figures figures_after_a_step(Simulation& sim) {
  sim.request_energy();
  sim.step();
  Figures f;
  f.low_platen_force = sim.group_force(1);
  f.elastic = sim.elastic_energy();
  f.dissipated = sim.dissipated_energy();
  f.kinetic = sim.energy().kinetic;
  f.contacts = sim.active_contacts();
  f.links = sim.link_count();
  f.damage = sim.particle_damage();
  f.state = sim.snapshot();
  f.migrations = sim.domain().migrations();
  return f;
}

Figures run_prism(std::uint64_t steps, std::shared_ptr<const Communicator> ranks, bool scattered = false,
                  int cells_x = 8) {
  Simulation sim = testing::crushed_prism({}, cells_x, 8, std::move(ranks), scattered);
  sim.run(steps);
  return figures_after_a_step(sim);
}

// The prism run on `size` thread-ranks: each rank's figures, by rank.
std::vector<Figures> prism_on_ranks(int size, std::uint64_t steps, bool scattered = false, int cells_x = 8) {
  testing::ThreadRanks ranks(size);
  std::mutex m;
  std::vector<Figures> got(static_cast<std::size_t>(size));
  ranks.run([&](std::shared_ptr<const Communicator> comm) {
    flush_subnormals_to_zero();
    Figures f = run_prism(steps, comm, scattered, cells_x);
    const std::lock_guard lock(m);
    got[static_cast<std::size_t>(comm->rank())] = std::move(f);
  });
  return got;
}

void expect_same(const Figures& one, const Figures& f, int rank, int size) {
  const std::string at = " on rank " + std::to_string(rank) + " of " + std::to_string(size);
  // The first rank's snapshot is the whole specimen; the others hold its scalars only.
  SimulationSnapshot expected = one.state;
  if (rank != 0) {
    expected.particles = {};
    expected.links.clear();
    expected.candidates.clear();
  }
  EXPECT_EQ(testing::state_difference(expected, f.state), "") << at;
  EXPECT_TRUE(testing::same_bits(one.low_platen_force, f.low_platen_force)) << at;
  EXPECT_TRUE(testing::same_bits(one.elastic, f.elastic)) << at;
  EXPECT_TRUE(testing::same_bits(one.dissipated, f.dissipated)) << at;
  EXPECT_TRUE(testing::same_bits(one.kinetic, f.kinetic)) << at;
  EXPECT_EQ(one.contacts, f.contacts) << at;
  EXPECT_EQ(one.links, f.links) << at;
  EXPECT_TRUE(testing::same_bits(one.damage, f.damage)) << at;
}

TEST(Domain, RanksGiveTheOneRankSimulationBitForBit) {
  flush_subnormals_to_zero();
  constexpr std::uint64_t kSteps = 3000;
  const Figures one = run_prism(kSteps, nullptr);
  // Every path of the step must have run for the comparison to mean something.
  ASSERT_GT(one.state.failures.tensile + one.state.failures.shear, 10u);
  ASSERT_GT(one.state.contacts_created, 10u);
  ASSERT_GT(one.contacts, 0u);
  for (int size : {2, 3}) {
    const std::vector<Figures> got = prism_on_ranks(size, kSteps);
    for (int r = 0; r < size; ++r) expect_same(one, got[static_cast<std::size_t>(r)], r, size);
    // The prism shortens across the cuts (slabs at 2 and 3 ranks): particles cross them and change rank.
    EXPECT_GT(got[0].migrations, 0u) << size << " ranks";
  }
}

// Boxes rather than slabs: a prism 3 cells long (0.06 x 0.04 x 0.04 m) in 4 parts is cut across x,
// then each half across y, so that particles cross cuts of two directions as it is crushed.
TEST(Domain, FourRanksInBoxesGiveTheOneRankSimulationBitForBit) {
  flush_subnormals_to_zero();
  constexpr std::uint64_t kSteps = 3000;
  const Figures one = run_prism(kSteps, nullptr, false, 3);
  ASSERT_GT(one.state.failures.tensile + one.state.failures.shear, 0u);
  const std::vector<Figures> got = prism_on_ranks(4, kSteps, false, 3);
  for (int r = 0; r < 4; ++r) expect_same(one, got[static_cast<std::size_t>(r)], r, 4);
  EXPECT_GT(got[0].migrations, 0u);
}

// A checkpoint borrows the state (Simulation::lend_snapshot): the first rank's view of it is the
// one-rank snapshot, and the ranks go on from the state they lent, bit for bit.
TEST(Domain, ALentSnapshotIsTheWholeStateAndTheRanksGoOn) {
  flush_subnormals_to_zero();
  Simulation at_half = testing::crushed_prism({}, 8, 8);
  at_half.run(1500);
  const SimulationSnapshot expected = at_half.snapshot();
  const Figures whole = run_prism(2499, nullptr);
  testing::ThreadRanks two(2);
  std::mutex m;
  std::vector<Figures> got(2);
  two.run([&](std::shared_ptr<const Communicator> comm) {
    flush_subnormals_to_zero();
    Simulation sim = testing::crushed_prism({}, 8, 8, comm);
    sim.run(1500);
    std::string difference = "not lent";
    sim.lend_snapshot([&](const SimulationSnapshot& s) {
      difference = comm->rank() == 0 ? testing::state_difference(expected, s) : "";
    });
    sim.run(999);
    Figures f = figures_after_a_step(sim);
    const std::lock_guard lock(m);
    EXPECT_EQ(difference, "") << "rank " << comm->rank();
    got[static_cast<std::size_t>(comm->rank())] = std::move(f);
  });
  for (int r = 0; r < 2; ++r) expect_same(whole, got[static_cast<std::size_t>(r)], r, 2);
}

// Who owns what changes no bit: particles dealt to 3 ranks by index, so that most interactions
// cross ranks and every rank holds ghosts all over the specimen.
TEST(Domain, AnyOwnershipGivesTheSameBits) {
  flush_subnormals_to_zero();
  const Figures one = run_prism(2000, nullptr);
  const std::vector<Figures> got = prism_on_ranks(3, 2000, true);
  for (int r = 0; r < 3; ++r) expect_same(one, got[static_cast<std::size_t>(r)], r, 3);
  EXPECT_EQ(got[0].migrations, 0u);
}

TEST(Domain, OneRankCountResumesAnother) {
  flush_subnormals_to_zero();
  const Figures whole = run_prism(2499, nullptr);  // and one step more
  // Two ranks take 1500 steps and a snapshot; three ranks restore it and go on.
  SimulationSnapshot half;
  testing::ThreadRanks two(2);
  two.run([&](std::shared_ptr<const Communicator> comm) {
    flush_subnormals_to_zero();
    Simulation sim = testing::crushed_prism({}, 8, 8, comm);
    sim.run(1500);
    SimulationSnapshot s = sim.snapshot();
    if (comm->rank() == 0) half = std::move(s);
  });
  testing::ThreadRanks three(3);
  std::mutex m;
  std::vector<Figures> got(3);
  three.run([&](std::shared_ptr<const Communicator> comm) {
    flush_subnormals_to_zero();
    Simulation sim = testing::crushed_prism({}, 8, 8, comm);
    sim.restore(half);
    sim.run(999);
    Figures f = figures_after_a_step(sim);
    const std::lock_guard lock(m);
    got[static_cast<std::size_t>(comm->rank())] = std::move(f);
  });
  for (int r = 0; r < 3; ++r) expect_same(whole, got[static_cast<std::size_t>(r)], r, 3);
}

}  // namespace
}  // namespace cdem
