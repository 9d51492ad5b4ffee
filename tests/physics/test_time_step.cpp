// The critical time step of docs/model.md 1.8: the automatic step is stable (below the exact limit
// 2 / omega_max of the linearised cluster), keeps the energy within the leapfrog's bound, twice it is
// not stable, and the run says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

// GCC 12 flags Eigen's AVX-512 packet code (blocked products, the 6 x 6 inverse) as maybe-uninitialized
// under -march=native, falsely (src/lab/measurements.cpp avoids those paths; a test cannot).
// The warnings are reported where the packet code is instantiated, after this header: they stay off
// for the whole file (-Wuninitialized: _mm512 intrinsics under the sanitizer build's -O2).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <Eigen/Dense>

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
  return Simulation(std::move(p), testing::intact_links(a), m, o);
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
  links.add<CohesiveMtlModel>(0, 1, {c.initial_distance}, intact);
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

// The linearised stiffness of the cluster about its stress-free start, assembled from docs/model.md 1.1,
// 1.5 and 1.7 (not from the solver): per link, with the half-gap lever arms ra, rb (ra + rb = D), the
// relative displacement of the contact point is Delta = uB - uA + rb n x thB + ra n x thA, its energy
// Kn (Delta.n)^2 / 2 + Ks |Delta_t|^2 / 2; with the MTL and equal radii theta_r = (thA - thB)_t / 2 and
// the energy is Kr |theta_r|^2 = (Kr / 4) |(thA - thB)_t|^2. Degrees of freedom (u, th) per particle,
// scaled by the mass and inertia: the eigenvalues are the squared angular frequencies omega_i^2.
struct Modes {
  Eigen::VectorXd omega2;  // ascending
  Eigen::MatrixXd shape;   // mass-normalised mode shapes, one per column
};

Modes linear_modes(const Simulation& sim, bool mtl) {
  const Particles& p = sim.particles();
  const InteractionList& links = sim.links();
  const auto n = static_cast<Eigen::Index>(6 * p.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  auto skew = [](const Vec3& v) {
    Eigen::Matrix3d s;
    s << 0, -v.z, v.y, v.z, 0, -v.x, -v.y, v.x, 0;
    return s;
  };
  for (std::size_t l = 0; l < links.size(); ++l) {
    const std::uint32_t a = links.a[l], b = links.b[l];
    const Vec3 branch = p.position[b] - p.position[a];
    const double d = norm(branch);
    const Vec3 nv = branch / d;
    const double half_gap = 0.5 * (d - p.radius[a] - p.radius[b]);
    const double ra = p.radius[a] + half_gap, rb = p.radius[b] + half_gap;
    const InteractionConstants c = links.constants<CohesiveMtlModel>(l, p.radius, law_settings(sim.material()));
    const Eigen::Vector3d ne(nv.x, nv.y, nv.z);
    const Eigen::Matrix3d nn = ne * ne.transpose(), tangent = Eigen::Matrix3d::Identity() - nn;
    Eigen::Matrix<double, 3, 12> bm;  // Delta = bm (uA, thA, uB, thB)
    bm << -Eigen::Matrix3d::Identity(), ra * skew(nv), Eigen::Matrix3d::Identity(), rb * skew(nv);
    const Eigen::Matrix3d dm = c.normal_stiffness * nn + c.shear_stiffness * tangent;
    Eigen::Matrix<double, 12, 12> kl = bm.transpose() * dm * bm;
    if (mtl) {
      const Eigen::Matrix3d kr = 0.5 * c.rolling_stiffness * tangent;
      kl.block<3, 3>(3, 3) += kr;
      kl.block<3, 3>(9, 9) += kr;
      kl.block<3, 3>(3, 9) -= kr;
      kl.block<3, 3>(9, 3) -= kr;
    }
    const Eigen::Index dof[2] = {6 * static_cast<Eigen::Index>(a), 6 * static_cast<Eigen::Index>(b)};
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) k.block<6, 6>(dof[i], dof[j]) += kl.block<6, 6>(6 * i, 6 * j);
  }
  Eigen::VectorXd inv_sqrt_m(n);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      inv_sqrt_m(static_cast<Eigen::Index>(6 * i + c)) = 1 / std::sqrt(p.mass(i));
      inv_sqrt_m(static_cast<Eigen::Index>(6 * i + 3 + c)) = 1 / std::sqrt(p.inertia(i));
    }
  const Eigen::MatrixXd scaled = inv_sqrt_m.asDiagonal() * k * inv_sqrt_m.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  return {eig.eigenvalues(), eig.eigenvectors()};
}

// Energy of velocity Verlet (the leapfrog with on-step velocities), derived for a linear system.
// Per mode i (unit mass, frequency w, step h), the map conserves exactly the shadow energy
//   H_i = v^2 / 2 + (1 - c_i) w^2 q^2 / 2,   c_i = (w h)^2 / 4,
// while the measured energy is E_i = v^2 / 2 + w^2 q^2 / 2 = H_i + c_i w^2 q^2 / 2. Since
// (1 - c_i) w^2 q^2 / 2 <= H_i, E_i lies in [H_i, H_i / (1 - c_i)]: the error is bounded for all time,
// with no drift, as long as c_i < 1 (w h < 2, the stability limit). Summed over the modes and written
// with the forces (w^2 q is the modal acceleration), E - H = (h^2 / 8) sum(|F|^2/m + |T|^2/I): the
// scheme conserves H = E - (h^2/8) sum(|F|^2/m + |T|^2/I), and E(t) stays in [H, H + sum_i c_i/(1-c_i) H_i].
// The H_i come from the state at the first measurement: v_i = phi_i . M^1/2 v, w_i^2 q_i = -phi_i . M^-1/2 F.
// (The start is not stress-free for the shear springs and the MTL: their first increment is v dt of the
// step before t = 0, so F(0) != 0 and E(0) > H. A part of those offsets that no displacement can undo
// holds a constant energy, which the bound also covers.) Only the geometric non-linearity (amplitudes
// of 1e-7 m and 1e-5 rad, spins of 1-6 rad/s turning the frames) departs from this.
struct Measure {
  double energy = 0, shadow = 0;
};

Measure measure(const Simulation& sim) {
  const Particles& p = sim.particles();  // after the step that measured: the forces at the energy's time
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) s += norm2(p.force[i]) / p.mass(i) + norm2(p.torque[i]) / p.inertia(i);
  const double h = sim.time_step();
  return {sim.energy().total(), sim.energy().total() - h * h / 8 * s};
}

// The state of the simulation as the modes' degrees of freedom: mass-scaled on-step velocities and
// inverse-mass-scaled forces, and the displacement (translation, accumulated rotation) from `start`.
Eigen::VectorXd scaled_velocity(const Particles& p, const Particles& before, double dt) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(6 * p.size()));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int c = 0; c < 3; ++c) {  // v(t) = v(t - dt/2) + dt/2 F(t)/m
      v(static_cast<Eigen::Index>(6 * i + c)) =
          std::sqrt(p.mass(i)) * (before.velocity[i][c] + 0.5 * dt * p.force[i][c] / p.mass(i));
      v(static_cast<Eigen::Index>(6 * i + 3 + c)) =
          std::sqrt(p.inertia(i)) * (before.angular_velocity[i][c] + 0.5 * dt * p.torque[i][c] / p.inertia(i));
    }
  return v;
}

Eigen::VectorXd scaled_force(const Particles& p) {
  Eigen::VectorXd f(static_cast<Eigen::Index>(6 * p.size()));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      f(static_cast<Eigen::Index>(6 * i + c)) = p.force[i][c] / std::sqrt(p.mass(i));
      f(static_cast<Eigen::Index>(6 * i + 3 + c)) = p.torque[i][c] / std::sqrt(p.inertia(i));
    }
  return f;
}

Eigen::VectorXd scaled_displacement(const Particles& p, const Particles& start) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(6 * p.size()));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      q(static_cast<Eigen::Index>(6 * i + c)) = std::sqrt(p.mass(i)) * (p.position[i][c] - start.position[i][c]);
      q(static_cast<Eigen::Index>(6 * i + 3 + c)) = std::sqrt(p.inertia(i)) * (p.rotation[i][c] - start.rotation[i][c]);
    }
  return q;
}

TEST(SolverTimeStep, AutomaticStepIsStableAndKeepsTheLeapfrogsEnergyBound) {
  for (bool mtl : {true, false}) {
    SCOPED_TRACE(mtl ? "mtl" : "no mtl");
    Simulation sim = loaded_cluster(mtl);
    const Modes modes = linear_modes(sim, mtl);
    const double h = sim.time_step();
    const double omega2_max = modes.omega2.maxCoeff(), omega_max = std::sqrt(omega2_max);
    // The estimate of docs/model.md 1.8 at s = 1 lies below the exact stability limit 2 / omega_max.
    EXPECT_LT(omega_max * h, 2.0);

    const Particles before = sim.particles();
    sim.request_energy();
    sim.step();
    const Measure m0 = measure(sim);
    const Particles start = sim.particles();
    // The modal shadow energies at the first measurement, and the bound on E(t) - H.
    const Eigen::VectorXd v = modes.shape.transpose() * scaled_velocity(start, before, h);
    const Eigen::VectorXd a = modes.shape.transpose() * scaled_force(start);
    double shadow_modes = 0, bound = 0;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const double w2 = modes.omega2(i), c = w2 * h * h / 4;
      const double potential = w2 > 1e-8 * omega2_max ? 0.5 * (1 - c) * a(i) * a(i) / w2 : 0.0;
      const double hi = 0.5 * v(i) * v(i) + potential;
      shadow_modes += hi;
      bound += c / (1 - c) * hi;
    }

    // The linearised stiffness is the solver's: over 20 steps, the change of the forces is -K times
    // the displacement (both mass-scaled), within the geometric non-linearity. After a step, the
    // particles hold the next positions and the forces at the previous ones: `start` has F(x0), and
    // `before` x0.
    const Eigen::VectorXd f_start = scaled_force(start);
    sim.run(20);
    const Eigen::VectorXd q = scaled_displacement(sim.particles(), before);
    sim.step();  // the forces at the positions and rotations q was taken at
    Eigen::VectorXd k_q(q.size());
    {
      Eigen::MatrixXd k = modes.shape * modes.omega2.asDiagonal() * modes.shape.transpose();
      k_q = k * q;
    }
    const Eigen::VectorXd df = scaled_force(sim.particles()) - f_start;
    const double stiffness_error = (df + k_q).norm() / df.norm();
    EXPECT_LT(stiffness_error, 1e-3);

    double lowest = INFINITY, highest = -INFINITY, shadow_error = 0;
    for (int i = 1; i < 20000; ++i) {
      const bool measuring = i % 50 == 0;
      if (measuring) sim.request_energy();
      ASSERT_NO_THROW(sim.step());
      if (!measuring) continue;
      const Measure m = measure(sim);
      lowest = std::min(lowest, (m.energy - m0.shadow) / m0.shadow);
      highest = std::max(highest, (m.energy - m0.shadow) / m0.shadow);
      shadow_error = std::max(shadow_error, std::abs(m.shadow - m0.shadow) / m0.shadow);
    }
    const double c_max = omega2_max * h * h / 4;
    std::printf("%s: omega_max dt %.4f; E(0) = H (1 + %.4f); (E - H) / H: bound %.4f (uniform c/(1-c) %.3f), "
                "measured %.3g to %.4f; H within %.2g; modes hold %.6f of H; |dF + K q| / |dF| %.2g\n",
                mtl ? "mtl" : "no mtl", omega_max * h, (m0.energy - m0.shadow) / m0.shadow, bound / m0.shadow,
                c_max / (1 - c_max), lowest, highest, shadow_error, shadow_modes / m0.shadow, stiffness_error);
    EXPECT_LE(shadow_modes, m0.shadow * (1 + 1e-6));  // the rest is the constant part of the offsets
    EXPECT_GT(lowest, -1e-3);                          // E >= H
    EXPECT_LT(highest, bound / m0.shadow + 1e-3);      // E <= H + sum c_i / (1 - c_i) H_i
    EXPECT_GT(highest, 0.3 * bound / m0.shadow);       // ... a bound that describes this run (0.67-0.70 of it)
    EXPECT_LT(shadow_error, 1e-3);                     // H is conserved: 40 times tighter than E here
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
