// ThreadGovernor on a machine whose speed per thread count is known: it settles on the fastest
// count, follows a load that comes and goes, and leaves a fixed count alone.
#include <gtest/gtest.h>

#include <functional>

#include "solver/thread_governor.hpp"

namespace cdem {
namespace {

// Runs `steps` steps, each taking seconds_per_step(threads of that step).
void run(ThreadGovernor& g, int steps, const std::function<double(int)>& seconds_per_step) {
  for (int i = 0; i < steps; ++i) g.step_took(seconds_per_step(g.threads()));
}

// Steps per second at each count: a quiet 4-core machine, and the same with 2 cores held elsewhere.
double quiet(int n) { return 1.0 / (1000.0 * n); }
// Beyond 2 threads, each step waits at its barriers for the threads sharing a core: slower and slower.
double busy(int n) { return n <= 2 ? 1.0 / (1000.0 * n) : 1.0 / (2000.0 * 4.0 / (n * n)); }

TEST(ThreadGovernor, StaysAtTheRequestedCountOnAQuietMachine) {
  ThreadGovernor g(4, true);
  run(g, 20000, quiet);
  EXPECT_EQ(g.threads(), 4);
  EXPECT_EQ(g.changes(), 0u);
}

TEST(ThreadGovernor, FindsTheFastestCountOnABusyMachineAndReturnsWhenTheLoadGoes) {
  ThreadGovernor g(4, true);
  run(g, 20000, busy);
  EXPECT_EQ(g.threads(), 2);
  run(g, 40000, quiet);  // the other process ended
  EXPECT_EQ(g.threads(), 4);
}

TEST(ThreadGovernor, OneStalledEpochDoesNotMoveIt) {
  ThreadGovernor g(2, true);
  int step = 0;
  run(g, 20000, [&](int n) { return ++step % 5000 < 50 ? 0.05 : quiet(n); });  // a 2.5 s stall now and then
  EXPECT_EQ(g.threads(), 2);
}

TEST(ThreadGovernor, AFixedCountIsKept) {
  ThreadGovernor g(4, false);
  run(g, 20000, busy);
  EXPECT_EQ(g.threads(), 4);
  ThreadGovernor one(1, true);
  run(one, 2000, busy);
  EXPECT_EQ(one.threads(), 1);
}

}  // namespace
}  // namespace cdem
