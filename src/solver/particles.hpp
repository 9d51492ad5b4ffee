// Rigid spheres with 6 degrees of freedom, as structure-of-arrays in contiguous memory.
// A domain owns its particles by index; nothing here is global, so a domain decomposition can
// hold one Particles per rank.
#pragma once
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/vec3.hpp"

namespace cdem {

// The mass and inertia of a sphere of the one material from its radius. The loops over the
// particles take it once, so that rho (4/3) pi is not recomputed (and divided by 3) for each.
struct MassRule {
  double per_cubed_radius = 0;  // rho (4/3) pi, kg/m^3
  double inertia_scale = 1;     // the factor on I of quasi-static runs
  double mass(double r) const { return per_cubed_radius * r * r * r; }              // m = rho (4/3) pi R^3, kg
  double inertia(double r) const { return 0.4 * mass(r) * r * r * inertia_scale; }  // I = (2/5) m R^2, kg.m^2
};

struct Particles {
  std::vector<Vec3> position;          // x at time t, m
  std::vector<Vec3> initial_position;  // x at t = 0 (displacement = position - initial_position)
  std::vector<Vec3> velocity;          // v at t - dt/2, m/s
  std::vector<Vec3> angular_velocity;  // omega at t - dt/2, rad/s
  std::vector<Vec3> rotation;          // accumulated rotation vector (sum of omega dt), rad
  std::vector<Vec3> force;             // sum of interaction forces at t, N
  std::vector<Vec3> torque;            // sum of interaction torques at t, N.m
  std::vector<double> radius;          // R, m
  std::vector<std::uint8_t> group;     // 0: free; k > 0: velocity group k (platens)
  // One material: the mass and inertia of a sphere follow from its radius, and are not kept
  // (16 bytes a DE, docs/performance.md "A million DEs").
  double density = 0;                   // rho, kg/m^3
  double rotational_inertia_scale = 1;  // the factor on I of quasi-static runs (SolverConfig)

  std::size_t size() const { return position.size(); }
  MassRule mass_rule() const { return {density * 4.0 / 3.0 * std::numbers::pi, rotational_inertia_scale}; }
  double mass(std::size_t i) const { return mass_rule().mass(radius[i]); }
  double inertia(std::size_t i) const { return mass_rule().inertia(radius[i]); }
  // Appends a sphere at rest of density rho (kg/m^3), that of the spheres already there.
  void add(const Vec3& centre, double r, double rho, std::uint8_t group_id = 0);
  void reserve(std::size_t n);  // room for n spheres: no array grows past its size while they are added
};

// A group of particles whose velocity is prescribed (docs/model.md 1.8; the platens of the lab).
struct VelocityGroup {
  Vec3 velocity;                        // the full-rate velocity, m/s
  bool prescribe[3] = {true, true, true};  // which translation components are imposed
  bool fix_rotation = false;            // angular velocity held at zero
};

}  // namespace cdem
