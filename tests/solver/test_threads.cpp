// Results do not depend on the number of OpenMP threads: each particle sums its interactions'
// actions in list order whatever thread evaluates them (solver/law_sweep.hpp).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "laws/cohesive_mtl_model.hpp"
#include "core/floating_point.hpp"
#include "support/crushed_prism.hpp"

namespace cdem {
namespace {

struct Outcome {
  Particles particles;
  InteractionList links;
  std::uint64_t broken = 0;
  std::uint64_t contacts = 0;
};

// The crushed prism breaks links and creates contacts: every code path of the step runs.
Outcome crush(int threads) {
  omp_set_num_threads(threads);
  flush_subnormals_to_zero();
  SolverOptions options;
  options.min_parallel_items = 0;  // every loop parallel, however short
  Simulation sim = testing::crushed_prism(options);
  sim.run(3000);
  Outcome out{sim.particles(), sim.links(), sim.failures().tensile + sim.failures().shear,
              sim.contacts_created()};
  omp_set_num_threads(omp_get_num_procs());
  return out;
}

template <class T>
bool bitwise_equal(const std::vector<T>& x, const std::vector<T>& y) {
  return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(T)) == 0;
}

TEST(SolverThreads, OneAndTwoThreadsGiveBitwiseEqualStates) {
  const Outcome one = crush(1), two = crush(2);
  ASSERT_GT(one.broken, 0u) << "the test must break links to cover the failure paths";
  ASSERT_GT(one.contacts, 0u) << "the test must create contacts to cover the detection";
  EXPECT_TRUE(bitwise_equal(one.particles.position, two.particles.position));
  EXPECT_TRUE(bitwise_equal(one.particles.velocity, two.particles.velocity));
  EXPECT_TRUE(bitwise_equal(one.particles.angular_velocity, two.particles.angular_velocity));
  EXPECT_EQ(one.broken, two.broken);
  EXPECT_EQ(one.contacts, two.contacts);
  bool same_history = one.links.size() == two.links.size();
  for (std::size_t k = 0; same_history && k < one.links.size(); ++k) {
    const InteractionHistory x = one.links.history<CohesiveMtlModel>(k), y = two.links.history<CohesiveMtlModel>(k);
    same_history = x.state == y.state && x.shear_force == y.shear_force && x.elastic_rolling_angle == y.elastic_rolling_angle;
  }
  EXPECT_TRUE(same_history);
}

}  // namespace
}  // namespace cdem
