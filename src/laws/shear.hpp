// Incremental shear force (docs/model.md 1.5), the update of YADE's ScGeom precompute/rotate:
// the stored vector is carried to the new tangent plane, then the tangential increment is added.
// The kinematic functions are templates on the number type T: double, or eight links at a time
// (core/lanes.hpp) on the hot path of the solver.
#pragma once
#include <cmath>

#include "core/vec3.hpp"

namespace cdem {

// The small rotation of the contact frame over one step: the turn of the normal plus the twist
// of the pair about it, spin = n_old x n_new + twist n_new, twist = dt/2 (wA + wB).n_new.
template <class T>
inline Vec3Of<T> frame_spin(const Vec3Of<T>& normal_old, const Vec3Of<T>& normal_new, const T& twist) {
  return cross(normal_old, normal_new) + twist * normal_new;
}

// Carries a vector stored in the contact frame to the new one:
// v - v x (n_old x n_new) - v x (twist n_new) = v - v x spin.
template <class T>
inline Vec3Of<T> carry_with_spin(const Vec3Of<T>& v, const Vec3Of<T>& spin) { return v - cross(v, spin); }

template <class T>
inline T twist_angle(const Vec3Of<T>& angular_velocity_a, const Vec3Of<T>& angular_velocity_b, const Vec3Of<T>& normal,
                     double dt) {
  return 0.5 * dt * dot(angular_velocity_a + angular_velocity_b, normal);
}

// Tangential relative displacement of the contact point during dt:
// v_rel = (vB + wB x (-rb n)) - (vA + wA x (ra n)),  dUs = (v_rel - (v_rel.n) n) dt.
template <class T>
inline Vec3Of<T> shear_increment(const Vec3Of<T>& velocity_a, const Vec3Of<T>& velocity_b,
                                 const Vec3Of<T>& angular_velocity_a, const Vec3Of<T>& angular_velocity_b,
                                 const Vec3Of<T>& normal, const T& branch_a, const T& branch_b, double dt) {
  const Vec3Of<T> v_rel = (velocity_b + cross(angular_velocity_b, -branch_b * normal)) -
                          (velocity_a + cross(angular_velocity_a, branch_a * normal));
  return tangential(v_rel, normal) * dt;
}

// Coulomb radial return: |Fs| <= limit (limit >= 0).
inline Vec3 cap_shear_force(const Vec3& shear_force, double limit) {
  const double magnitude2 = norm2(shear_force);
  if (magnitude2 <= limit * limit) return shear_force;
  return shear_force * (limit / std::sqrt(magnitude2));
}

}  // namespace cdem
