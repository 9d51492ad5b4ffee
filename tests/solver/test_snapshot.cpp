// Simulation::snapshot / restore: a fresh simulation that restores a snapshot steps on bitwise as
// the one that took it, and a snapshot that does not fit is refused before anything changes.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "core/floating_point.hpp"
#include "support/crushed_prism.hpp"
#include "support/same_state.hpp"

namespace cdem {
namespace {

// The crushed prism loses most of its links early; by the snapshot its first contacts have formed,
// and after it more links break and more contacts form: the restored link histories, contact
// candidates and Verlet positions all matter.
constexpr std::uint64_t kBefore = 3000, kAfter = 1000;

TEST(CheckpointSnapshot, RestoredSimulationStepsOnBitwiseLikeTheOriginal) {
  flush_subnormals_to_zero();
  Simulation original = testing::crushed_prism();
  original.run(kBefore);
  const SimulationSnapshot taken = original.snapshot();
  original.run(kAfter);

  Simulation restored = testing::crushed_prism();
  restored.restore(taken);
  EXPECT_EQ(testing::state_difference(restored.snapshot(), taken, true), "");
  ASSERT_GT(restored.active_contacts(), 0u) << "a contact must be live at the snapshot";
  restored.run(kAfter);

  ASSERT_GT(original.failures().tensile + original.failures().shear, taken.failures.tensile + taken.failures.shear)
      << "links must break after the snapshot";
  ASSERT_GT(original.contacts_created(), taken.contacts_created) << "contacts must form after the snapshot";
  EXPECT_EQ(testing::state_difference(original.snapshot(), restored.snapshot()), "");
}

TEST(CheckpointSnapshot, RestoreRefusesAnotherParticleCountAndLeavesTheSimulationAsItWas) {
  Simulation small = testing::crushed_prism({}, 3);
  small.run(10);
  Simulation sim = testing::crushed_prism();
  const SimulationSnapshot before = sim.snapshot();
  EXPECT_THROW(sim.restore(small.snapshot()), InputError);
  EXPECT_EQ(testing::state_difference(sim.snapshot(), before, true), "");
}

TEST(CheckpointSnapshot, RestoreRefusesAnInteractionNamingNoParticle) {
  Simulation sim = testing::crushed_prism();
  SimulationSnapshot s = sim.snapshot();
  s.links.b.back() = static_cast<std::uint32_t>(s.particles.size());
  EXPECT_THROW(sim.restore(s), InputError);
}

// The law phase adds -F to a and F to b: a pair of one particle would have no meaning (and its
// force would cancel) whatever it held.
TEST(CheckpointSnapshot, RestoreRefusesAnInteractionOfOneParticle) {
  Simulation sim = testing::crushed_prism();
  SimulationSnapshot s = sim.snapshot();
  s.links.b.back() = s.links.a.back();
  try {
    sim.restore(s);
    ADD_FAILURE() << "restored";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("to itself"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cdem
