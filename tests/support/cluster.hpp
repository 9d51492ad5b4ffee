// A bonded cluster ready for the solver, built through the real assembly.
#pragma once
#include "assembly/assembly.hpp"
#include "solver/simulation.hpp"

namespace cdem::testing {

inline InteractionList intact_links(const Assembly& a) {
  InteractionList links;
  InteractionHistory intact;
  intact.state = InteractionState::intact;
  for (std::size_t k = 0; k < a.links.size(); ++k) links.add(a.links[k][0], a.links[k][1], a.constants[k], intact);
  return links;
}

inline Particles particles_of(const Assembly& a, double density, bool with_groups) {
  Particles p;
  for (std::size_t i = 0; i < a.spheres.size(); ++i)
    p.add(a.spheres.centre[i], a.spheres.radius[i], density, with_groups ? a.group[i] : 0);
  return p;
}

}  // namespace cdem::testing
