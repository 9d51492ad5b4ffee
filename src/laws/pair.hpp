// What every interaction model shares: the kinematics of a pair of spheres going in, and the actions
// on the two spheres coming out. Plain data: the laws know nothing about the solver.
#pragma once
#include <cstdint>

#include "core/vec3.hpp"

namespace cdem {

// How a bonded interaction failed.
enum class FailureMode : std::uint8_t { none, tensile, shear };

// The stiffnesses of an interaction that the critical time step sees: N/m, N/m, N.m/rad.
struct PairStiffness {
  double normal = 0, shear = 0, rolling = 0;
};

// The kinematics of a pair at time t: positions at t, mid-step velocities (t - dt/2).
template <class T>
struct PairKinematicsOf {
  Vec3Of<T> position_a, position_b;
  T radius_a = 0, radius_b = 0;
  Vec3Of<T> velocity_a, velocity_b;
  Vec3Of<T> angular_velocity_a, angular_velocity_b;
  double dt = 0;
};
using PairKinematics = PairKinematicsOf<double>;

// What an interaction does to its two spheres. The force on a is -force_b.
template <class T>
struct PairActionsOf {
  Vec3Of<T> force_b;             // F = Fn n + Fs on b, N
  Vec3Of<T> torque_a, torque_b;  // from the forces at the contact point and from the MTL, N.m
  Vec3Of<T> rolling_moment;      // Mr, the MTL moment on b (the moment on a is -Mr), N.m
  Vec3Of<T> shear_force;         // Fs on b, N (part of force_b)
  T normal_force = 0;            // Fn, positive in compression, N
  bool broke_now = false;        // the link broke during this evaluation (scalar laws only: the
                                 // eight-at-once path leaves failing links to them)
  FailureMode failure = FailureMode::none;  // how, when broke_now
};
using PairActions = PairActionsOf<double>;

}  // namespace cdem
