// Moment Transfer Law (docs/model.md 1.7; Eqs. 5-9 of Omar & Daudeville 2026): objective rolling of the
// contact point for polydisperse spheres, and an elastic-perfectly-plastic vector return mapping.
// Templates on the number type T (double, or the lanes of core/lanes.hpp): the alternatives are
// selected rather than branched to, so that eight links go through them at once.
#pragma once
#include <cmath>

#include "core/vec3.hpp"

namespace cdem {

// Eqs. 5-6. n_old, n_new: the normals at t and t+dt; branch_a, branch_b: ra, rb; w: mid-step.
// dUr = 1/2 [ (ra - rb)(n - n') + dt (ra wA - rb wB) x n ],
// dtheta_r = |dUr| / rbar * (n x dUr) / |n x dUr|, rbar = (ra + rb)/2 (n: the normal at t).
template <class T>
inline Vec3Of<T> rolling_increment(const Vec3Of<T>& normal_old, const Vec3Of<T>& normal_new, const T& branch_a,
                                   const T& branch_b, const Vec3Of<T>& angular_velocity_a,
                                   const Vec3Of<T>& angular_velocity_b, double dt) {
  using std::sqrt;
  const Vec3Of<T> travel =
      0.5 * ((branch_a - branch_b) * (normal_old - normal_new) +
             cross(dt * (branch_a * angular_velocity_a - branch_b * angular_velocity_b), normal_old));
  const Vec3Of<T> axis = cross(normal_old, travel);
  const T axis_norm2 = norm2(axis);
  const T mean_branch = 0.5 * (branch_a + branch_b);
  // |dUr| / (rbar |n x dUr|), and no increment where n x dUr = 0
  const Vec3Of<T> increment = axis * sqrt(norm2(travel) / (axis_norm2 * mean_branch * mean_branch));
  return select(axis_norm2 == 0, Vec3Of<T>{}, increment);
}

template <class T>
struct RollingResultOf {
  Vec3Of<T> moment;                 // Mr, applied +Mr to b and -Mr to a, N.m
  Vec3Of<T> elastic_rolling_angle;  // theta_e = theta_r - theta_p after the return mapping
};
using RollingResult = RollingResultOf<double>;

// Eqs. 8-9 as a vector return mapping (CHOICE of docs/model.md: no jump when rolling reverses through 0),
// written on the elastic rolling angle theta_e = theta_r - theta_p, the one vector an interaction keeps:
// M_trial = Kr (theta_e)_L; on yield Mr = Mplas M_trial/|M_trial|, and theta_e gives up (M_trial - Mr)/Kr,
// what theta_p gains in the form with two vectors. The normal part of theta_e, which no moment sees, stays.
template <class T>
inline RollingResultOf<T> rolling_moment(const Vec3Of<T>& elastic_rolling_angle, const Vec3Of<T>& normal,
                                         const T& rolling_stiffness, const T& plastic_moment) {
  using std::sqrt;
  const Vec3Of<T> trial = rolling_stiffness * tangential(elastic_rolling_angle, normal);
  const T magnitude2 = norm2(trial);
  const auto yielding = !(magnitude2 <= plastic_moment * plastic_moment);
  RollingResultOf<T> out{trial, elastic_rolling_angle};
  if (any_of(yielding)) {  // a square root and two divisions that the elastic links are spared
    const Vec3Of<T> moment = trial * (plastic_moment / sqrt(magnitude2));
    out.moment = select(yielding, moment, trial);
    out.elastic_rolling_angle =
        select(yielding, elastic_rolling_angle + (moment - trial) / rolling_stiffness, elastic_rolling_angle);
  }
  return out;
}

}  // namespace cdem
