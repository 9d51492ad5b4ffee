// A bonded cluster ready for the solver, built through the real assembly.
#pragma once
#include "assembly/assembly.hpp"
#include "laws/cohesive_mtl_model.hpp"
#include "solver/simulation.hpp"

namespace cdem::testing {

// The assembly's links as new links of the paper's model (the solver derives their constants, Eq. 2).
inline InteractionList intact_links(const Assembly& a) {
  InteractionList links;
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    const auto [i, j] = a.links[k];
    links.add<CohesiveMtlModel>(i, j, CohesiveMtlModel::link_stored(a.spheres.radius[i], a.spheres.radius[j],
                                                                    a.link_distance[k]),
                                CohesiveMtlModel::link_history());
  }
  return links;
}

inline Particles particles_of(const Assembly& a, double density, bool with_groups) {
  Particles p;
  for (std::size_t i = 0; i < a.spheres.size(); ++i)
    p.add(a.spheres.centre[i], a.spheres.radius[i], density, with_groups ? a.group[i] : 0);
  return p;
}

}  // namespace cdem::testing
