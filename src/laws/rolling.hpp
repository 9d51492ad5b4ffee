// Moment Transfer Law (MODEL.md 1.7; Eqs. 5-9 of Omar & Daudeville 2026): objective rolling of the
// contact point for polydisperse spheres, and an elastic-perfectly-plastic vector return mapping.
#pragma once
#include <cmath>

#include "core/vec3.hpp"

namespace cdem {

// Eqs. 5-6. n_old, n_new: the normals at t and t+dt; branch_a, branch_b: ra, rb; w: mid-step.
// dUr = 1/2 [ (ra - rb)(n - n') + dt (ra wA - rb wB) x n ],
// dtheta_r = |dUr| / rbar * (n x dUr) / |n x dUr|, rbar = (ra + rb)/2 (n: the normal at t).
inline Vec3 rolling_increment(const Vec3& normal_old, const Vec3& normal_new, double branch_a, double branch_b,
                              const Vec3& angular_velocity_a, const Vec3& angular_velocity_b, double dt) {
  const Vec3 travel = 0.5 * ((branch_a - branch_b) * (normal_old - normal_new) +
                             cross(dt * (branch_a * angular_velocity_a - branch_b * angular_velocity_b), normal_old));
  const Vec3 axis = cross(normal_old, travel);
  const double axis_norm2 = norm2(axis);
  if (axis_norm2 == 0) return {};
  const double mean_branch = 0.5 * (branch_a + branch_b);
  return axis * std::sqrt(norm2(travel) / (axis_norm2 * mean_branch * mean_branch));  // |dUr| / (rbar |n x dUr|)
}

struct RollingResult {
  Vec3 moment;                 // Mr, applied +Mr to b and -Mr to a, N.m
  Vec3 plastic_rolling_angle;  // theta_p after the return mapping
};

// Eqs. 8-9 as a vector return mapping (CHOICE of MODEL.md: no jump when rolling reverses through 0).
// rolling_angle_in_plane: theta_r_L; plastic_rolling_angle: theta_p (normal to n).
inline RollingResult rolling_moment(const Vec3& rolling_angle_in_plane, const Vec3& plastic_rolling_angle,
                                    double rolling_stiffness, double plastic_moment) {
  const Vec3 trial = rolling_stiffness * (rolling_angle_in_plane - plastic_rolling_angle);
  const double magnitude2 = norm2(trial);
  if (magnitude2 <= plastic_moment * plastic_moment) return {trial, plastic_rolling_angle};
  const Vec3 moment = trial * (plastic_moment / std::sqrt(magnitude2));
  return {moment, rolling_angle_in_plane - moment / rolling_stiffness};
}

}  // namespace cdem
