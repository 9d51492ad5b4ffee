// Two equal free spheres on one cohesive link, moving along the link only: a single degree of freedom
// that the solver integrates with the leapfrog and Cundall's local damping of docs/model.md 1.8, checked
// against closed-form results.
//
// The mode. With the spheres at xA, xB and delta = |xB - xA| - D_init, the link pushes B by
// -Kn delta and A by +Kn delta, so delta'' = -(2 Kn / m) delta: omega^2 = 2 Kn / m (reduced mass m/2),
// period 2 pi sqrt(m / (2 Kn)). Each sphere sees the same motion mirrored, so the per-component local
// damping of each sphere is the damping of this one mode.
//
// Local damping (src/solver/integrator.cpp): F <- F - lambda |F| sign(v), v the on-step velocity.
// Take B (A is its mirror) and write F = -k x for its own displacement x from the centre, k = 2 Kn.
//   - Moving away from the centre (x v > 0, say x > 0, v > 0): |F| = k x and sign(v) = 1, so
//     F_eff = -k x - lambda k x = -(1 + lambda) k x: the spring is stiffer by (1 + lambda).
//   - Moving back (x v < 0): F_eff = -(1 - lambda) k x: softer by (1 - lambda).
// Each quarter cycle is a conservative oscillator with its own stiffness, so energy is conserved within
// it. From an extreme A0 back to the centre: m v^2 / 2 = (1 - lambda) k A0^2 / 2; from the centre out to
// the next (opposite) extreme A1: (1 + lambda) k A1^2 / 2 = m v^2 / 2. Hence, per HALF cycle,
//   A1 / A0 = sqrt((1 - lambda) / (1 + lambda))                       (0.8165 at lambda = 0.2)
// and (1 - lambda) / (1 + lambda) per full cycle. The first lobe, from the centre at speed u (of delta),
// reaches u / (omega sqrt(1 + lambda)); each lobe lasts a quarter period of each stiffness,
//   T_half = (pi / 2) (1 / (omega sqrt(1 + lambda)) + 1 / (omega sqrt(1 - lambda))).
// For omega dt -> 0 these are exact. The leapfrog's own error is O((omega dt)^2); the damping switches
// stiffness at the first step after the turning point (v changes sign between steps), which costs the
// amplitude ratio little (below 1e-4 at omega dt = 0.005) but shifts each lobe's duration by up to
// about 0.65 lambda omega dt (a reimplementation of the update in Python gives the same figures, lobe
// by lobe): the half period is held to 2 lambda omega dt.
//
// Undamped, the leapfrog's positions obey x_{n+1} - 2 x_n + x_{n-1} = -(omega dt)^2 x_n exactly, so they
// oscillate with the discrete period 2 pi dt / theta, cos(theta) = 1 - (omega dt)^2 / 2: 1 + O((omega dt)^2)
// times the continuous one (-1.7e-5 at omega dt = 0.02, -4.5 % at omega dt = 1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "laws/cohesive_mtl_model.hpp"
#include "laws/stiffness.hpp"
#include "solver/simulation.hpp"

namespace cdem {
namespace {

constexpr double radius = 0.005, density = 3900;

struct Trace {
  std::vector<double> time, opening;  // after each step: t and delta = D - D_init
  double omega = 0;                   // sqrt(2 Kn / m), from the link's Kn and the sphere's mass
  double dt = 0;
  InteractionState final_state = InteractionState::none;
};

// The spheres start at the link's rest distance, moving apart at relative speed `speed`.
Trace oscillate(double lambda, double omega_dt, double periods, double speed) {
  Material m;
  Particles p;
  p.add({0, 0, 0}, radius, density);
  p.add({2 * radius, 0, 0}, radius, density);
  p.velocity[0] = {-0.5 * speed, 0, 0};
  p.velocity[1] = {0.5 * speed, 0, 0};
  const InteractionConstants c = interaction_constants(radius, radius, 2 * radius, m);
  InteractionList links;
  InteractionHistory intact;
  intact.state = InteractionState::intact;
  links.add<CohesiveMtlModel>(0, 1, {c.initial_distance}, intact);
  SolverOptions o;
  o.local_damping = lambda;
  o.detect_contacts = false;
  Simulation sim(std::move(p), std::move(links), m, o);

  Trace t;
  const double mass = density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  t.omega = std::sqrt(2 * c.normal_stiffness / mass);
  t.dt = omega_dt / t.omega;
  sim.set_fixed_time_step(t.dt);
  const auto steps = static_cast<long>(periods * 2 * std::numbers::pi / omega_dt);
  for (long i = 0; i < steps; ++i) {
    sim.step();
    const Particles& q = sim.particles();
    t.time.push_back(sim.time());
    t.opening.push_back(norm(q.position[1] - q.position[0]) - c.initial_distance);
  }
  t.final_state = sim.links().history<CohesiveMtlModel>(0).state;
  return t;
}

// The times delta crosses zero (linear interpolation between steps) and the largest |delta| of each
// lobe between two crossings, the lobe before the first crossing included.
struct Lobes {
  std::vector<double> crossings, amplitudes;
};

Lobes lobes(const Trace& t) {
  Lobes l;
  double peak = 0;
  for (std::size_t i = 0; i < t.opening.size(); ++i) {
    const double d = t.opening[i];
    if (i > 0 && (t.opening[i - 1] > 0) != (d > 0)) {
      const double prev = t.opening[i - 1];
      l.crossings.push_back(t.time[i] - t.dt * d / (d - prev));
      l.amplitudes.push_back(peak);
      peak = 0;
    }
    peak = std::max(peak, std::abs(d));
  }
  return l;
}

const double speed = 0.05;  // m/s: a lobe of about 0.1 um, a tenth of the tensile peak opening (1 um)

TEST(SolverDamping, LocalDampingShrinksEachHalfCycleBySqrtOfOneMinusOverOnePlusLambda) {
  for (double lambda : {0.2, 0.4}) {
    SCOPED_TRACE(lambda);
    const double omega_dt = 0.005;
    const Trace t = oscillate(lambda, omega_dt, 4, speed);
    EXPECT_EQ(t.final_state, InteractionState::intact);
    const Lobes l = lobes(t);
    ASSERT_GE(l.amplitudes.size(), 6u);
    const double expected = std::sqrt((1 - lambda) / (1 + lambda));
    for (std::size_t k = 1; k < l.amplitudes.size(); ++k)
      EXPECT_NEAR(l.amplitudes[k] / l.amplitudes[k - 1], expected, 1e-3 * expected) << "lobe " << k;
    // The per-full-cycle ratio (1 - lambda) / (1 + lambda) taken per half cycle would be 0.667 at 0.2:
    // the tolerance above is 0.1 % of 0.8165.
    const double first = speed / (t.omega * std::sqrt(1 + lambda));
    EXPECT_NEAR(l.amplitudes[0], first, 1e-3 * first);
    const double half_period = 0.5 * std::numbers::pi / t.omega * (1 / std::sqrt(1 + lambda) + 1 / std::sqrt(1 - lambda));
    for (std::size_t k = 1; k < l.crossings.size(); ++k)
      EXPECT_NEAR(l.crossings[k] - l.crossings[k - 1], half_period, 2 * lambda * omega_dt * half_period) << "lobe " << k;
  }
}

TEST(SolverDamping, UndampedTwoSpheresOscillateWithPeriodTwoPiSqrtOfMOverTwoKn) {
  const Trace t = oscillate(0.0, 0.02, 20, speed);
  EXPECT_EQ(t.final_state, InteractionState::intact);
  const Lobes l = lobes(t);
  ASSERT_GE(l.crossings.size(), 39u);
  const double period = 2 * (l.crossings.back() - l.crossings.front()) / static_cast<double>(l.crossings.size() - 1);
  const double expected = 2 * std::numbers::pi / t.omega;  // 2 pi sqrt(m / (2 Kn))
  EXPECT_NEAR(period, expected, 1e-4 * expected);          // the leapfrog's share: 1.7e-5
  // No damping: every lobe as large as the first, u / omega.
  for (double a : l.amplitudes) EXPECT_NEAR(a, speed / t.omega, 1e-4 * speed / t.omega);
}

TEST(SolverDamping, AtHalfTheCriticalStepThePeriodIsTheLeapfrogsDiscreteOne) {
  // omega dt = 1: the discrete period is 4.5 % shorter than the continuous one; a scheme of another
  // order (or a wrong mass or stiffness) would miss 2 pi dt / theta.
  const Trace t = oscillate(0.0, 1.0, 40, speed);
  const Lobes l = lobes(t);
  ASSERT_GE(l.crossings.size(), 79u);
  const double period = 2 * (l.crossings.back() - l.crossings.front()) / static_cast<double>(l.crossings.size() - 1);
  const double theta = std::acos(1 - 0.5 * 1.0 * 1.0);
  const double discrete = 2 * std::numbers::pi * t.dt / theta, continuous = 2 * std::numbers::pi / t.omega;
  EXPECT_NEAR(period, discrete, 1e-4 * discrete);
  EXPECT_LT(period, 0.96 * continuous);
}

}  // namespace
}  // namespace cdem
