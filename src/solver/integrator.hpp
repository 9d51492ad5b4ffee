// Explicit leapfrog for rigid spheres with Cundall local damping (docs/model.md 1.8).
#pragma once
#include <cstdint>
#include <vector>

#include "solver/particles.hpp"

namespace cdem {

struct StepMotion {
  double max_relative_travel = 0;  // max |v| dt / R over the particles
  double max_rotation = 0;         // max |omega| dt, rad
  bool finite = true;              // no NaN or infinity appeared
};

// v+ = v- + dt F/m, x += dt v+, omega+ = omega- + dt T/I, with the local damping
// F_k <- F_k - lambda_d |F_k| sign(v_k) per component, v_k taken on-step (v- + dt/2 F/m, as YADE).
// Prescribed components of a velocity group are set to ramp * group velocity instead.
// Runs on the calling thread when there are at most min_parallel_items particles. `subset`: the
// particles to move (a rank's own), all when null.
StepMotion integrate_leapfrog(Particles& p, const std::vector<VelocityGroup>& groups, double ramp, double dt,
                              double local_damping, long min_parallel_items = 0, int threads = 0,  // 0: OpenMP's
                              const std::vector<std::uint32_t>* subset = nullptr);

}  // namespace cdem
