// The critical time step of docs/model.md 1.8: the automatic step is stable, twice it is not, and the
// run says so.
#include <gtest/gtest.h>

#include <cmath>

#include "laws/cohesive_mtl_model.hpp"
#include "core/error.hpp"
#include "laws/stiffness.hpp"
#include "support/cluster.hpp"
#include "support/lattice_packing.hpp"

namespace cdem {
namespace {

// An elastic cluster (strengths out of reach: failure or rolling plasticity would cap a blow-up
// and hide it). With the MTL the spheres are equal: for unequal radii the MTL stiffness is not
// symmetric and pumps energy whatever the step (docs/physics-notes.md), so only damping holds it.
Simulation loaded_cluster(bool mtl) {
  Material m;
  m.mtl.enabled = mtl;
  m.mtl.eta = 1e9;
  m.tension_cutoff = 1e13;
  m.cohesion = 1e13;
  const double r_max = mtl ? 0.006 : 0.0075;
  const SpherePacking packing = testing::fcc_packing(2, 2, 2, 0.02, r_max == 0.006 ? 0.006 : 0.005, r_max, 0.05, 11);
  AssemblyOptions ao;
  ao.coordination = 6;
  const Assembly a = assemble(packing, ao);
  Particles p = testing::particles_of(a, 3900, false);
  for (std::size_t i = 0; i < p.size(); ++i) p.angular_velocity[i] = {3.0 * (i % 3), -2.0 * (i % 2), 1.0};
  p.velocity[0] = {0.05, 0.02, -0.03};
  SolverOptions o;
  o.local_damping = 0;
  o.time_step_safety = 1.0;  // the critical estimate itself, no margin
  return Simulation(std::move(p), testing::intact_links(a, m), m, o);
}

TEST(SolverTimeStep, TwoSpheresMatchTheAnalyticCriticalStep) {
  // Two equal spheres on one link: the axial mode has omega^2 = 2 Kn / m, so dt_crit = 2/omega
  // = sqrt(2 m / Kn), which is the estimate's translational term. Rotation must be stiffer here.
  const double r = 0.005, rho = 3900;
  Material m;
  m.mtl.enabled = false;
  Particles p;
  p.add({0, 0, 0}, r, rho);
  p.add({2 * r, 0, 0}, r, rho);
  const InteractionConstants c = interaction_constants(r, r, 2 * r, m);
  InteractionList links;
  InteractionHistory intact;
  intact.state = InteractionState::intact;
  links.add<CohesiveMtlModel>(0, 1, c, intact);
  Simulation sim(std::move(p), std::move(links), m, SolverOptions{});
  const double mass = rho * 4.0 / 3.0 * M_PI * r * r * r;
  const double inertia = 0.4 * mass * r * r;
  const double expected = std::sqrt(2.0) * std::sqrt(std::min(mass / c.normal_stiffness,
                                                              inertia / (c.shear_stiffness * r * r)));
  EXPECT_NEAR(sim.critical_time_step(), expected, 1e-12 * expected);
}

TEST(SolverTimeStep, RollingStiffnessShortensTheStep) {
  EXPECT_LT(loaded_cluster(true).critical_time_step(), loaded_cluster(false).critical_time_step());
}

TEST(SolverTimeStep, AutomaticStepIsStable) {
  for (bool mtl : {true, false}) {
    Simulation sim = loaded_cluster(mtl);
    sim.request_energy();
    sim.step();
    const double e0 = sim.energy().total();
    EXPECT_NO_THROW(sim.run(20000));
    sim.request_energy();
    sim.step();
    EXPECT_LT(sim.energy().total(), 1.1 * e0) << "mtl " << mtl;
  }
}

TEST(SolverTimeStep, TwiceTheStepBlowsUpAndSaysSo) {
  for (bool mtl : {true, false}) {
    Simulation sim = loaded_cluster(mtl);
    sim.set_fixed_time_step(2 * sim.critical_time_step());
    try {
      sim.run(20000);
      ADD_FAILURE() << "twice the time step ran 20000 steps without blowing up (mtl " << mtl << ")";
    } catch (const RunError& e) {
      EXPECT_NE(std::string(e.what()).find("time_step_safety"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace cdem
