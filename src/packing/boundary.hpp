// Boundary treatment (docs/model.md 3, step 10). The virtual spheres (radius 100 L outside every
// boundary face) are the Domain's and take part in every four-contact placement. Here each real
// sphere that crosses the boundary is pushed inward by half the excess and shrunk by as much, so
// that it touches the boundary; spheres that fall below rmin are deleted and their places refilled
// by four-contact placement.
#pragma once
#include <cstddef>

#include "packing/placement.hpp"

namespace cdem::packing {

struct BoundaryResult {
  std::size_t pushed = 0, deleted = 0, refilled = 0;
};

// `refill` false only pushes and deletes.
BoundaryResult treat_boundary(SphereGrid& grid, const Domain& domain, Placer& placer, bool refill);

}  // namespace cdem::packing
