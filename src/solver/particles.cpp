#include "solver/particles.hpp"

#include <stdexcept>
#include <string>

namespace cdem {

void Particles::reserve(std::size_t n) {
  for (auto* v : {&position, &initial_position, &velocity, &angular_velocity, &rotation, &force, &torque}) v->reserve(n);
  radius.reserve(n);
  group.reserve(n);
}

void Particles::add(const Vec3& centre, double r, double rho, std::uint8_t group_id) {
  if (position.empty()) density = rho;
  if (rho != density)
    throw std::invalid_argument("Particles::add: a sphere of density " + std::to_string(rho) +
                                " kg/m^3 among spheres of " + std::to_string(density) + ": one material only");
  position.push_back(centre);
  initial_position.push_back(centre);
  velocity.push_back({});
  angular_velocity.push_back({});
  rotation.push_back({});
  force.push_back({});
  torque.push_back({});
  radius.push_back(r);
  group.push_back(group_id);
}

}  // namespace cdem
