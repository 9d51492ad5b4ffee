// The pieces of a pair law that do not depend on the model: the geometry of the pair over a step
// (docs/model.md 1.1), the incrementally carried shear force (1.5) and the actions of a force at the
// contact point. Templates on the number type T: double, or eight pairs at once (core/lanes.hpp).
#pragma once
#include <type_traits>

#include "laws/pair.hpp"
#include "laws/shear.hpp"

namespace cdem {

// Geometry of the pair at t, and its normal at t - dt.
template <class T>
struct PairGeometryOf {
  T distance;            // D
  Vec3Of<T> normal;      // n, from a to b
  Vec3Of<T> normal_old;  // n at t - dt (n itself for a pair at rest)
  T branch_a;            // ra = Ra + (D - Ra - Rb)/2: a's centre to the contact point (docs/model.md 1.1)
  T branch_b;            // rb = Rb + (D - Ra - Rb)/2, so that ra + rb = D
  Vec3Of<T> spin;        // rotation of the contact frame over the step (shear.hpp frame_spin)
};
using PairGeometry = PairGeometryOf<double>;

// The normal at t - dt is that of the positions the step came from, x(t) - v dt (the leapfrog step
// x(t) = x(t - dt) + v dt, to round-off): no interaction keeps its normal between steps (24 bytes a
// link). A pair at rest or in a common translation has n_old = n exactly.
template <class T>
inline PairGeometryOf<T> pair_geometry(const PairKinematicsOf<T>& k) {
  const Vec3Of<T> branch = k.position_b - k.position_a;
  const T distance = norm(branch);
  const Vec3Of<T> normal = branch / distance;
  const T half_gap = 0.5 * (distance - k.radius_a - k.radius_b);
  const Vec3Of<T> branch_old = branch - (k.velocity_b - k.velocity_a) * k.dt;
  const Vec3Of<T> normal_old = branch_old / norm(branch_old);
  const T twist = twist_angle(k.angular_velocity_a, k.angular_velocity_b, normal, k.dt);
  return {distance, normal, normal_old, k.radius_a + half_gap, k.radius_b + half_gap,
          frame_spin(normal_old, normal, twist)};
}
// The stored shear force carried to the new plane plus the elastic increment -Ks dUs.
template <class T>
inline Vec3Of<T> trial_shear_force(const PairKinematicsOf<T>& k, const PairGeometryOf<T>& g, const T& shear_stiffness,
                                   const Vec3Of<T>& shear_force) {
  const Vec3Of<T> carried = carry_with_spin(shear_force, g.spin);
  const Vec3Of<T> increment = shear_increment(k.velocity_a, k.velocity_b, k.angular_velocity_a,
                                              k.angular_velocity_b, g.normal, g.branch_a, g.branch_b, k.dt);
  return tangential(carried - shear_stiffness * increment, g.normal);
}

// Force F = Fn n + Fs on b at the contact point, -F on a, and the MTL moment (+M on b, -M on a).
template <class T>
inline PairActionsOf<T> pair_actions(const PairGeometryOf<T>& g, const std::type_identity_t<T>& normal_force,
                                     const Vec3Of<std::type_identity_t<T>>& shear_force,
                                     const Vec3Of<std::type_identity_t<T>>& moment) {
  PairActionsOf<T> out;
  out.normal_force = normal_force;
  out.shear_force = shear_force;
  out.force_b = normal_force * g.normal + shear_force;
  const Vec3Of<T> n_cross_fs = cross(g.normal, shear_force);  // n x F = n x Fs
  out.torque_a = -g.branch_a * n_cross_fs - moment;           // ra n x (-F) - Mr
  out.torque_b = -g.branch_b * n_cross_fs + moment;           // (-rb n) x F + Mr
  out.rolling_moment = moment;
  return out;
}

}  // namespace cdem
