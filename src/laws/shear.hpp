// Incremental shear force (MODEL.md 1.5), the update of YADE's ScGeom precompute/rotate:
// the stored vector is carried to the new tangent plane, then the tangential increment is added.
#pragma once
#include "core/vec3.hpp"

namespace cdem {

// Carries a vector stored in the contact frame from the old normal to the new one, including the
// twist of the pair about n: v - v x (n_old x n_new) - v x (twist n_new), twist = dt/2 (wA+wB).n_new.
inline Vec3 carry_to_new_plane(const Vec3& v, const Vec3& normal_old, const Vec3& normal_new, double twist) {
  return v - cross(v, cross(normal_old, normal_new)) - cross(v, twist * normal_new);
}

inline double twist_angle(const Vec3& angular_velocity_a, const Vec3& angular_velocity_b,
                          const Vec3& normal, double dt) {
  return 0.5 * dt * dot(angular_velocity_a + angular_velocity_b, normal);
}

// Tangential relative displacement of the contact point during dt:
// v_rel = (vB + wB x (-rb n)) - (vA + wA x (ra n)),  dUs = (v_rel - (v_rel.n) n) dt.
inline Vec3 shear_increment(const Vec3& velocity_a, const Vec3& velocity_b, const Vec3& angular_velocity_a,
                            const Vec3& angular_velocity_b, const Vec3& normal, double branch_a,
                            double branch_b, double dt) {
  const Vec3 v_rel = (velocity_b + cross(angular_velocity_b, -branch_b * normal)) -
                     (velocity_a + cross(angular_velocity_a, branch_a * normal));
  return tangential(v_rel, normal) * dt;
}

// Coulomb radial return: |Fs| <= limit (limit >= 0).
inline Vec3 cap_shear_force(const Vec3& shear_force, double limit) {
  const double magnitude = norm(shear_force);
  if (magnitude <= limit) return shear_force;
  return magnitude > 0 ? shear_force * (limit / magnitude) : shear_force;
}

}  // namespace cdem
