#include "solver/particles.hpp"

#include <numbers>

namespace cdem {

void Particles::reserve(std::size_t n) {
  for (auto* v : {&position, &initial_position, &velocity, &angular_velocity, &rotation, &force, &torque}) v->reserve(n);
  for (auto* v : {&radius, &mass, &inertia}) v->reserve(n);
  group.reserve(n);
}

void Particles::add(const Vec3& centre, double r, double rho, std::uint8_t group_id) {
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  position.push_back(centre);
  initial_position.push_back(centre);
  velocity.push_back({});
  angular_velocity.push_back({});
  rotation.push_back({});
  force.push_back({});
  torque.push_back({});
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  group.push_back(group_id);
}

}  // namespace cdem
