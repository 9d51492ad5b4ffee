// A small polydisperse prism between two platens that close in fast enough to break links and
// create contacts within a few thousand steps, so that every code path of the step runs.
#pragma once
#include "support/cluster.hpp"
#include "support/lattice_packing.hpp"

namespace cdem::testing {

// 16 * cells_x particles; `coordination` below 12 leaves close pairs unlinked, so that contacts
// form early. The same arguments always give the same simulation. ranks: shared by that many
// ranks, in the parts of a bisection (solver/bisection.hpp), when given; scattered: each particle to a rank by its index
// instead, with no geometry at all (fixed, no migration).
inline Simulation crushed_prism(const SolverOptions& options = {}, int cells_x = 4, double coordination = 8,
                                std::shared_ptr<const Communicator> ranks = nullptr, bool scattered = false) {
  const Material m;
  const SpherePacking packing = fcc_packing(cells_x, 2, 2, 0.02, 0.005, 0.0075, 0.08, 5);
  AssemblyOptions ao;
  ao.platen_thickness = 0.012;
  ao.coordination = coordination;
  const Assembly a = assemble(packing, ao);
  VelocityGroup low, high;
  low.velocity = {3.0, 0, 0};
  high.velocity = {-3.0, 0, 0};
  low.prescribe[1] = low.prescribe[2] = high.prescribe[1] = high.prescribe[2] = false;
  Domain domain;
  if (ranks && !scattered) domain = Domain::bisected(ranks, a.spheres.centre, 1);
  if (ranks && scattered) {
    std::vector<std::uint16_t> owner(a.spheres.size());
    for (std::size_t i = 0; i < owner.size(); ++i) owner[i] = static_cast<std::uint16_t>((7 * i + 3) % ranks->size());
    domain = Domain(ranks, std::move(owner));
  }
  return Simulation(particles_of(a, 3900, true), intact_links(a), m, options, {low, high}, std::move(domain));
}

}  // namespace cdem::testing
