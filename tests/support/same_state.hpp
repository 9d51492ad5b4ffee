// Bitwise comparison of two simulation states, field by field, naming the fields that differ.
#pragma once
#include <cstring>
#include <string>
#include <vector>

#include "solver/simulation.hpp"

namespace cdem::testing {

// Same bits, for types without padding (numbers, Vec3): -0 differs from +0, a NaN equals itself.
template <class T>
bool same_bits(const T& x, const T& y) {
  return std::memcmp(&x, &y, sizeof(T)) == 0;
}
template <class T>
bool same_bits(const std::vector<T>& x, const std::vector<T>& y) {
  return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(T)) == 0);
}


inline bool same_groups(const std::vector<VelocityGroup>& x, const std::vector<VelocityGroup>& y) {
  bool same = x.size() == y.size();
  for (std::size_t k = 0; same && k < x.size(); ++k)
    same = same_bits(x[k].velocity, y[k].velocity) && x[k].fix_rotation == y[k].fix_rotation &&
           x[k].prescribe[0] == y[k].prescribe[0] && x[k].prescribe[1] == y[k].prescribe[1] &&
           x[k].prescribe[2] == y[k].prescribe[2];
  return same;
}

// The names of the fields in which x and y differ ("" when none). The phase times are wall-clock
// seconds, so they are compared only when asked (a state read back from a file).
inline std::string state_difference(const SimulationSnapshot& x, const SimulationSnapshot& y,
                                    bool with_phase_times = false) {
  std::string diff;
  auto check = [&diff](const std::string& name, bool same) {
    if (!same) diff += (diff.empty() ? "" : ", ") + name;
  };
  const Particles &p = x.particles, &q = y.particles;
  check("position", same_bits(p.position, q.position));
  check("initial_position", same_bits(p.initial_position, q.initial_position));
  check("velocity", same_bits(p.velocity, q.velocity));
  check("angular_velocity", same_bits(p.angular_velocity, q.angular_velocity));
  check("rotation", same_bits(p.rotation, q.rotation));
  check("force", same_bits(p.force, q.force));
  check("torque", same_bits(p.torque, q.torque));
  check("radius", same_bits(p.radius, q.radius));
  check("density", p.density == q.density && p.rotational_inertia_scale == q.rotational_inertia_scale);
  check("group", same_bits(p.group, q.group));
  auto check_list = [&check](const std::string& n, const InteractionList& l, const InteractionList& m) {
    check(n + ".a", same_bits(l.a, m.a));
    check(n + ".b", same_bits(l.b, m.b));
    check(n + ".constants", same_bits(l.constant_blocks, m.constant_blocks));
    check(n + ".history", same_bits(l.history_values, m.history_values) && same_bits(l.history_flags, m.history_flags));
  };
  check_list("links", x.links, y.links);
  check_list("candidates", x.candidates, y.candidates);
  check("position_at_build", same_bits(x.position_at_build, y.position_at_build));
  check("groups", same_groups(x.groups, y.groups));
  check("ramp", same_bits(x.ramp, y.ramp));
  check("dt", same_bits(x.dt, y.dt));
  check("dt_critical", same_bits(x.dt_critical, y.dt_critical));
  check("dt_fixed", same_bits(x.dt_fixed, y.dt_fixed));
  check("dt_previous", same_bits(x.dt_previous, y.dt_previous));
  check("time", same_bits(x.time, y.time));
  check("steps", x.steps == y.steps);
  check("steps_since_refresh", x.steps_since_refresh == y.steps_since_refresh);
  check("contacts_created", x.contacts_created == y.contacts_created);
  check("failures", x.failures.tensile == y.failures.tensile && x.failures.shear == y.failures.shear);
  if (with_phase_times)
    check("times", same_bits(x.times.detection, y.times.detection) && same_bits(x.times.laws, y.times.laws) &&
                       same_bits(x.times.zero_and_energy, y.times.zero_and_energy) &&
                       same_bits(x.times.integration, y.times.integration));
  return diff;
}

}  // namespace cdem::testing
