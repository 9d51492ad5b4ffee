#include "solver/integrator.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace cdem {
namespace {

// One component: the damped acceleration update of a free degree of freedom.
inline double damped_rate(double load, double rate, double inv_mass, double dt, double damping) {
  const double on_step = rate + 0.5 * dt * load * inv_mass;
  const double sign = on_step > 0 ? 1.0 : (on_step < 0 ? -1.0 : 0.0);
  return rate + dt * (load - damping * std::abs(load) * sign) * inv_mass;
}

// The loop over particles index(0), ..., index(n - 1): a template, so that the loop over all of
// them compiles as it did before ranks had subsets (an index read per particle cost 7 % there).
template <class Index>
StepMotion integrate_each(Particles& p, const std::vector<VelocityGroup>& groups, double ramp, double dt,
                          double local_damping, long n, Index index, long min_parallel_items, int team) {
  double max_travel = 0, max_rotation = 0;
  bool finite = true;
  const MassRule rule = p.mass_rule();
#pragma omp parallel for schedule(static) reduction(max : max_travel, max_rotation) reduction(&& : finite) \
    if (n > min_parallel_items) num_threads(team)
  for (long q = 0; q < n; ++q) {
    const std::size_t i = index(q);
    const VelocityGroup* g = p.group[i] > 0 ? &groups[p.group[i] - 1] : nullptr;
    const double inv_m = 1.0 / rule.mass(p.radius[i]), inv_i = 1.0 / rule.inertia(p.radius[i]);
    Vec3& v = p.velocity[i];
    Vec3& w = p.angular_velocity[i];
    for (int k = 0; k < 3; ++k) {
      if (g && g->prescribe[k])
        v[k] = ramp * g->velocity[k];
      else
        v[k] = damped_rate(p.force[i][k], v[k], inv_m, dt, local_damping);
      if (g && g->fix_rotation)
        w[k] = 0;
      else
        w[k] = damped_rate(p.torque[i][k], w[k], inv_i, dt, local_damping);
    }
    p.position[i] += dt * v;
    p.rotation[i] += dt * w;
    max_travel = std::max(max_travel, norm(v) * dt / p.radius[i]);
    max_rotation = std::max(max_rotation, norm(w) * dt);
    finite = finite && is_finite(v) && is_finite(w) && is_finite(p.position[i]);
  }
  return {max_travel, max_rotation, finite};
}

}  // namespace

StepMotion integrate_leapfrog(Particles& p, const std::vector<VelocityGroup>& groups, double ramp, double dt,
                              double local_damping, long min_parallel_items, int threads,
                              const std::vector<std::uint32_t>* subset) {
  const int team = threads > 0 ? threads : omp_get_max_threads();
  if (subset == nullptr)
    return integrate_each(p, groups, ramp, dt, local_damping, static_cast<long>(p.size()),
                          [](long q) { return static_cast<std::size_t>(q); }, min_parallel_items, team);
  const std::uint32_t* const ids = subset->data();
  return integrate_each(p, groups, ramp, dt, local_damping, static_cast<long>(subset->size()),
                        [ids](long q) { return static_cast<std::size_t>(ids[q]); }, min_parallel_items, team);
}

}  // namespace cdem
