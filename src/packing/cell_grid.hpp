// A uniform grid of cubic cells over a box: the cell arithmetic shared by the packing's spatial
// indexes (spheres, tets, boundary faces). Points outside the box fall into the border cells, so
// a query box clamped the same way still finds everything stored (no item is ever lost).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "core/vec3.hpp"

namespace cdem::packing {

class CellGrid {
 public:
  CellGrid() = default;
  // Cells of side about `cell` (never more than `max_cells` in all) covering [lo, hi].
  CellGrid(const Vec3& lo, const Vec3& hi, double cell, std::size_t max_cells = std::size_t{1} << 22) : lo_(lo) {
    const Vec3 span = hi - lo;
    double h = cell;
    for (;;) {
      std::size_t total = 1;
      for (int d = 0; d < 3; ++d) {
        n_[d] = std::max(1, static_cast<int>(std::ceil(span[d] / h)));
        total *= static_cast<std::size_t>(n_[d]);
      }
      if (total <= max_cells) break;
      h *= 1.25;
    }
    h_ = h;
    inv_h_ = 1.0 / h;
  }

  std::size_t cell_count() const { return static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]; }
  int cells(int d) const { return n_[d]; }
  double cell_size() const { return h_; }
  Vec3 cell_centre(int i, int j, int k) const { return lo_ + Vec3{i + 0.5, j + 0.5, k + 0.5} * h_; }
  // Is p in the box the cells cover (where a cell's content says something about p)?
  bool covers(const Vec3& p) const {
    for (int d = 0; d < 3; ++d)
      if (!(p[d] >= lo_[d] && p[d] <= lo_[d] + n_[d] * h_)) return false;
    return true;
  }
  int axis(const Vec3& p, int d) const {
    const double t = std::floor((p[d] - lo_[d]) * inv_h_);
    if (!(t >= 0)) return 0;  // also catches NaN
    return t >= n_[d] - 1 ? n_[d] - 1 : static_cast<int>(t);
  }
  std::array<int, 3> cell_of(const Vec3& p) const { return {axis(p, 0), axis(p, 1), axis(p, 2)}; }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n_[1] + static_cast<std::size_t>(j)) * n_[0] + static_cast<std::size_t>(i);
  }
  std::size_t index_of(const Vec3& p) const { return index(axis(p, 0), axis(p, 1), axis(p, 2)); }

  // Calls f(cell index) for every cell meeting the box [a, b] (clamped to the grid).
  template <class F>
  void for_each_cell(const Vec3& a, const Vec3& b, F&& f) const {
    const std::array<int, 3> lo = cell_of(a), hi = cell_of(b);
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) f(index(i, j, k));
  }

 private:
  Vec3 lo_;
  double h_ = 1, inv_h_ = 1;
  int n_[3] = {1, 1, 1};
};

}  // namespace cdem::packing
