// The solver with the second interaction model (material.model = linear_contact): two free spheres
// collide head on without damping or friction. Momentum is conserved to round-off, the collision is
// elastic (a linear spring gives back its energy: restitution 1), and it lasts half the period of
// the two-body oscillator, pi sqrt(mu / Kn) with mu = m/2 (Cundall & Strack 1979). A snapshot of
// the other model's interactions is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "laws/linear_contact_model.hpp"
#include "solver/simulation.hpp"

namespace cdem {
namespace {

constexpr double r = 0.005, rho = 2400, v0 = 0.05;  // m, kg/m^3, m/s (each sphere)

Material linear_contact() {
  Material m;
  m.model = "linear_contact";
  return m;
}

Simulation colliding_pair() {
  Particles p;
  p.add({0, 0, 0}, r, rho);
  p.add({2 * r, 0, 0}, r, rho);  // just touching: the automatic time step needs a loaded pair
  p.velocity[0] = {v0, 0, 0};
  p.velocity[1] = {-v0, 0, 0};
  SolverOptions o;
  o.local_damping = 0;
  o.verlet_skin = 1e-3;
  return Simulation(std::move(p), InteractionList{}, linear_contact(), o);
}

TEST(LinearContactSolver, HeadOnCollisionIsElasticAndLastsHalfAPeriod) {
  Simulation sim = colliding_pair();
  ASSERT_EQ(sim.model().name(), "linear_contact");
  const double m = sim.particles().mass(0);
  const double kn = LinearContactModel::contact_constants(r, r, sim.material()).normal_stiffness;
  const double half_period = std::numbers::pi * std::sqrt(0.5 * m / kn);
  // The automatic step (0.6 of the critical one) resolves a collision with under 3 steps: take 200.
  sim.set_fixed_time_step(half_period / 200);
  double t_first = -1, t_last = -1;
  for (int i = 0; i < 200000 && !(t_first >= 0 && sim.active_contacts() == 0 && sim.time() > t_last); ++i) {
    sim.step();
    if (sim.active_contacts() > 0) {
      if (t_first < 0) t_first = sim.time();
      t_last = sim.time();
    }
    const double momentum = m * (sim.particles().velocity[0].x + sim.particles().velocity[1].x);
    ASSERT_NEAR(momentum, 0.0, 1e-12 * m * v0) << "step " << i;
  }
  ASSERT_GE(t_first, 0.0) << "the spheres never touched";
  EXPECT_EQ(sim.contacts_created(), 1u);
  // Restitution 1: they leave at the speed they came, to the scheme's O(dt) error.
  EXPECT_NEAR(sim.particles().velocity[1].x, v0, 2e-3 * v0);
  EXPECT_NEAR(sim.particles().velocity[0].x, -v0, 2e-3 * v0);
  const double steps_in_contact = half_period / sim.time_step();
  ASSERT_GT(steps_in_contact, 20.0) << "the collision must span many steps for the test to mean something";
  EXPECT_NEAR(t_last - t_first, half_period, 2 * sim.time_step());
  // No rotation without friction or an offset.
  EXPECT_EQ(norm(sim.particles().angular_velocity[0]), 0.0);
}

TEST(LinearContactSolver, RefusesAnotherModelsSnapshot) {
  Simulation linear = colliding_pair();
  Particles p;
  p.add({0, 0, 0}, r, rho);
  p.add({2 * r, 0, 0}, r, rho);
  Simulation cohesive(std::move(p), InteractionList{}, Material{}, SolverOptions{});
  for (int i = 0; i < 10; ++i) linear.step();  // a contact exists in its list
  ASSERT_GT(linear.candidates().size(), 0u);
  EXPECT_THROW(cohesive.restore(linear.snapshot()), InputError);
}

TEST(LinearContactSolver, AnUnknownModelIsBadInput) {
  Material m;
  m.model = "hertz";
  Particles p;
  p.add({0, 0, 0}, r, rho);
  p.add({2 * r, 0, 0}, r, rho);
  try {
    Simulation sim(std::move(p), InteractionList{}, m, SolverOptions{});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cohesive_mtl, linear_contact"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cdem
