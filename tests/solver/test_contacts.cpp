// Contact detection: a contact keeps its history across Verlet-list rebuilds (a skin that forces a
// rebuild nearly every step gives bitwise the same contact as a wide one), and linked pairs never
// become contacts.
#include <gtest/gtest.h>

#include "laws/cohesive_mtl_model.hpp"
#include "laws/stiffness.hpp"
#include "solver/simulation.hpp"

namespace cdem {
namespace {

// Two never-linked spheres, pressed together and slid past each other at prescribed velocities.
InteractionHistory slide_contact(double skin, int steps) {
  const double r = 0.005;
  Material m;
  Particles p;
  p.add({0, 0, 0}, r, 3900, 1);
  p.add({2 * r - 1e-6, 0, 0}, r, 3900, 2);
  VelocityGroup fixed, moving;
  moving.velocity = {-1e-3, 2e-2, 0};
  SolverOptions o;
  o.verlet_skin = skin;
  o.min_parallel_items = 0;
  Simulation sim(std::move(p), InteractionList{}, m, o, {fixed, moving});
  sim.run(static_cast<std::uint64_t>(steps));
  EXPECT_EQ(sim.contacts_created(), 1u);
  return sim.candidates().history<CohesiveMtlModel>(0);
}

TEST(SolverContacts, HistorySurvivesVerletRebuilds) {
  const InteractionHistory wide = slide_contact(1e-3, 3000), tight = slide_contact(1e-9, 3000);
  ASSERT_EQ(wide.state, InteractionState::contact);
  EXPECT_GT(norm(wide.shear_force), 0.0);
  EXPECT_EQ(tight.state, wide.state);
  EXPECT_TRUE(tight.shear_force == wide.shear_force);
  EXPECT_TRUE(tight.elastic_rolling_angle == wide.elastic_rolling_angle);
}

TEST(SolverContacts, LinkedPairsAreNeverContacts) {
  const double r = 0.005;
  Material m;
  Particles p;
  p.add({0, 0, 0}, r, 3900, 1);
  p.add({2 * r - 1e-6, 0, 0}, r, 3900, 2);  // overlapping, and linked
  InteractionList links;
  InteractionHistory intact;
  intact.state = InteractionState::intact;
  links.add<CohesiveMtlModel>(0, 1, {2 * r - 1e-6}, intact);
  VelocityGroup fixed, moving;
  moving.velocity = {-1e-3, 0, 0};
  Simulation sim(std::move(p), std::move(links), m, SolverOptions{}, {fixed, moving});
  sim.run(500);
  EXPECT_EQ(sim.candidates().size(), 0u);
  EXPECT_EQ(sim.contacts_created(), 0u);
  EXPECT_EQ(sim.links().history<CohesiveMtlModel>(0).state, InteractionState::intact);
}

}  // namespace
}  // namespace cdem
