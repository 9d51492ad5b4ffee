#include "packing/boundary.hpp"

#include <vector>

namespace cdem::packing {

BoundaryResult treat_boundary(SphereGrid& grid, const Domain& domain, Placer& placer, bool refill) {
  const PlacementRules& rules = placer.rules();
  BoundaryResult res;
  std::vector<Vec3> holes;
  const std::size_t n = grid.ids();
  for (std::uint32_t id = 0; id < n; ++id) {
    if (!grid.alive(id)) continue;
    Ball b = grid.ball(id);
    const bool inside = domain.fit_inside(b, rules.tol);
    if (inside && b.r == grid.ball(id).r) continue;  // untouched
    ++res.pushed;
    if (!inside || b.r < rules.rmin) {
      grid.remove(id);
      ++res.deleted;
      if (inside) holes.push_back(b.c);
    } else {
      grid.update(id, b);
    }
  }
  if (refill)
    for (const Vec3& p : holes)
      if (placer.place(p, false)) ++res.refilled;
  return res;
}

}  // namespace cdem::packing
