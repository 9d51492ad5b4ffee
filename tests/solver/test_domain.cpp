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

TEST(SlabOwners, BalancesTheCountAlongTheLongestAxis) {
  std::vector<Vec3> x;
  for (int i = 0; i < 1000; ++i) x.push_back({0.01 * (i % 7), 0.003 * i, 0.02 * (i % 3)});  // y is the longest
  const auto owner = slab_owners(x, 3, 1);
  std::vector<int> count(3, 0);
  std::vector<double> lo(3, 1e9), hi(3, -1e9);
  for (std::size_t i = 0; i < x.size(); ++i) {
    ++count[owner[i]];
    lo[owner[i]] = std::min(lo[owner[i]], x[i].y);
    hi[owner[i]] = std::max(hi[owner[i]], x[i].y);
  }
  EXPECT_LE(*std::max_element(count.begin(), count.end()) - *std::min_element(count.begin(), count.end()), 1);
  EXPECT_LT(hi[0], lo[1]);
  EXPECT_LT(hi[1], lo[2]);
}

TEST(SlabOwners, RefusesMoreRanksThanTheParticlesAllow) {
  const std::vector<Vec3> x(100, Vec3{});
  EXPECT_NO_THROW(slab_owners(x, 1));
  try {
    slab_owners(x, 2, 64);
    FAIL() << "2 ranks of 64 particles from 100";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 1 ranks"), std::string::npos) << e.what();
  }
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

Figures run_prism(std::uint64_t steps, std::shared_ptr<const Communicator> ranks, bool scattered = false) {
  Simulation sim = testing::crushed_prism({}, 8, 8, std::move(ranks), scattered);
  sim.run(steps);
  return figures_after_a_step(sim);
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
    testing::ThreadRanks ranks(size);
    std::mutex m;
    std::vector<Figures> got(static_cast<std::size_t>(size));
    ranks.run([&](std::shared_ptr<const Communicator> comm) {
      flush_subnormals_to_zero();
      Figures f = run_prism(kSteps, comm);
      const std::lock_guard lock(m);
      got[static_cast<std::size_t>(comm->rank())] = std::move(f);
    });
    for (int r = 0; r < size; ++r) expect_same(one, got[static_cast<std::size_t>(r)], r, size);
    // The prism shortens along the slabs' axis: particles cross the cuts and change rank.
    EXPECT_GT(got[0].migrations, 0u) << size << " ranks";
  }
}

// Who owns what changes no bit: particles dealt to 3 ranks by index, so that most interactions
// cross ranks and every rank holds ghosts all over the specimen.
TEST(Domain, AnyOwnershipGivesTheSameBits) {
  flush_subnormals_to_zero();
  const Figures one = run_prism(2000, nullptr);
  testing::ThreadRanks ranks(3);
  std::mutex m;
  std::vector<Figures> got(3);
  ranks.run([&](std::shared_ptr<const Communicator> comm) {
    flush_subnormals_to_zero();
    Figures f = run_prism(2000, comm, true);
    const std::lock_guard lock(m);
    got[static_cast<std::size_t>(comm->rank())] = std::move(f);
  });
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
