// Conservation of energy by the undamped explicit scheme with elastic interactions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "laws/cohesive_mtl_model.hpp"
#include "laws/stiffness.hpp"
#include "support/cluster.hpp"
#include "support/lattice_packing.hpp"

namespace cdem {
namespace {

SolverOptions undamped(double safety) {
  SolverOptions o;
  o.local_damping = 0;
  o.time_step_safety = safety;
  o.detect_contacts = false;
  return o;
}

// Largest |E(t) - E(0)| / E(0) over the run, E = kinetic + elastic.
double max_energy_drift(Simulation& sim, int steps) {
  sim.request_energy();
  sim.step();
  const double e0 = sim.energy().total();
  double worst = 0;
  for (int i = 1; i < steps; ++i) {
    if (i % 50 == 0) sim.request_energy();
    sim.step();
    if (i % 50 == 0) worst = std::max(worst, std::abs(sim.energy().total() - e0) / e0);
  }
  return worst;
}

Simulation two_sphere_oscillator(double safety) {
  const double r = 0.005, rho = 3900;
  Material m;
  Particles p;
  p.add({0, 0, 0}, r, rho);
  p.add({2 * r, 0, 0}, r, rho);
  // Opening, sliding and rolling at once, all within the elastic range of the link.
  p.velocity[0] = {-0.05, -0.2, 0.0};
  p.velocity[1] = {0.05, 0.2, 0.1};
  p.angular_velocity[0] = {5, 0, 10};
  p.angular_velocity[1] = {0, -5, -10};
  InteractionList links;
  InteractionHistory intact;
  intact.state = InteractionState::intact;
  links.add<CohesiveMtlModel>(0, 1, {2 * r}, intact);
  return Simulation(std::move(p), std::move(links), m, undamped(safety));
}

TEST(SolverEnergy, TwoSphereOscillatorConservesEnergy) {
  Simulation sim = two_sphere_oscillator(0.02);
  EXPECT_LT(max_energy_drift(sim, 100000), 1e-3);
  EXPECT_EQ(sim.links().history<CohesiveMtlModel>(0).state, InteractionState::intact);  // stayed elastic: the test is fair
  EXPECT_GT(norm(sim.links().history<CohesiveMtlModel>(0).shear_force), 0.0);
}

Simulation bonded_cluster(double r_min, double r_max, bool mtl, double safety) {
  Material m;
  m.mtl.enabled = mtl;
  m.micro_macro = paper_micro_macro(mtl);
  const SpherePacking packing = testing::fcc_packing(2, 2, 2, 0.02, r_min, r_max, 0.05, 7);
  AssemblyOptions ao;
  ao.coordination = 6;
  const Assembly a = assemble(packing, ao);
  Particles p = testing::particles_of(a, 3900, false);
  std::mt19937_64 rng(3);
  auto jiggle = [&rng] { return (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5); };
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] = {0.1 * jiggle(), 0.1 * jiggle(), 0.1 * jiggle()};
    p.angular_velocity[i] = {10 * jiggle(), 10 * jiggle(), 10 * jiggle()};
  }
  return Simulation(std::move(p), testing::intact_links(a), m, undamped(safety));
}

bool all_intact(const Simulation& sim) {
  for (std::size_t k = 0; k < sim.links().size(); ++k)
    if (sim.links().history<CohesiveMtlModel>(k).state != InteractionState::intact) return false;
  return true;
}

// Equal spheres: the MTL stores Kr |theta_r|^2 (docs/model.md 1.7), so the whole cluster is conservative.
TEST(SolverEnergy, EqualSphereClusterWithMtlConservesEnergy) {
  Simulation sim = bonded_cluster(0.006, 0.006, true, 0.02);
  EXPECT_LT(max_energy_drift(sim, 100000), 1e-3);
  EXPECT_TRUE(all_intact(sim));
}

// Unequal spheres without the MTL (whose rolling measure has no potential for unequal radii).
TEST(SolverEnergy, PolydisperseClusterWithoutMtlConservesEnergy) {
  Simulation sim = bonded_cluster(0.005, 0.0075, false, 0.02);
  EXPECT_LT(max_energy_drift(sim, 100000), 1e-3);
  EXPECT_TRUE(all_intact(sim));
}

}  // namespace
}  // namespace cdem
