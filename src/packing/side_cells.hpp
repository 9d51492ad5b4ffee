// Which side of a closed surface (the true surface, geometry/surface_tree.hpp) the cells of a grid
// lie on, for the cells it does not cross: the inside test of a point deep in the solid, where
// the surface's nearest point is far and a search for it long (on the axis of a cylinder, every
// triangle of its round surface is as near), is then one look-up.
#pragma once
#include <vector>

#include "geometry/surface_tree.hpp"
#include "packing/cell_grid.hpp"

namespace cdem::packing {

class SideCells {
 public:
  SideCells() = default;
  // Cells of side about `cell` over [lo, hi], which must hold the surface.
  SideCells(const SurfaceTree& surface, const Vec3& lo, const Vec3& hi, double cell);

  // +1 (inside) or -1 (outside) for p in a cell the surface does not cross; 0 for a crossed cell,
  // where the surface passes within crossed_reach() of p, and beyond the grid (outside).
  signed char side(const Vec3& p) const { return grid_.covers(p) ? side_[grid_.index_of(p)] : -1; }
  double crossed_reach() const { return std::sqrt(3.0) * grid_.cell_size(); }

 private:
  CellGrid grid_;
  std::vector<signed char> side_;
};

}  // namespace cdem::packing
