// The tet mesh's boundary triangles indexed on a uniform grid (packing/cell_grid.hpp) for the
// domain's queries: the triangles near a point, the nearest within a reach and, per cell, a lower
// bound on the distance to every triangle (so that a point far from all is answered at once) and
// the side (inside or outside) of the cells no triangle crosses.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "packing/cell_grid.hpp"

namespace cdem::packing {

struct Triangle {
  Vec3 a, b, c;
  Vec3 normal;    // unit, outward
  Vec3 centroid;
};

Triangle make_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

// The point of triangle t closest to p.
Vec3 closest_point(const Triangle& t, const Vec3& p);

class FaceIndex {
 public:
  FaceIndex() = default;
  // Cells of side about `cell` over [lo, hi]; each triangle's box is padded by `pad`.
  FaceIndex(std::vector<Triangle> faces, const Vec3& lo, const Vec3& hi, double cell, double pad);

  struct Nearest {
    double distance;  // m
    Vec3 point;       // on the triangle
    std::uint32_t face;
    Vec3 normal;      // the face's
  };
  // The nearest point of the triangles within `reach` of p, if any.
  std::optional<Nearest> nearest(const Vec3& p, double reach) const;

  // Is every triangle known to be farther than `reach` from p (from the cell's bound alone)?
  bool clear_of(const Vec3& p, double reach) const;
  // +1 (inside) or -1 (outside) for a point in a cell no triangle crosses, once set_sides has
  // given them; 0 otherwise.
  signed char side(const Vec3& p) const;
  // Sets the side of every cell no triangle crosses from `inside(its centre)`.
  void set_sides(const std::function<bool(const Vec3&)>& inside);

  // The triangles whose padded box meets the cube of half-side `reach` around p, ascending.
  void near(const Vec3& p, double reach, std::vector<std::uint32_t>& out) const;
  const std::vector<Triangle>& faces() const { return faces_; }

 private:
  void build_clearance();

  std::vector<Triangle> faces_;
  CellGrid cells_;
  std::vector<std::uint32_t> start_, items_;  // CSR: cell -> triangles whose padded box meets it
  std::vector<std::pair<Vec3, Vec3>> box_;
  // Per cell: a lower bound on the distance from any of its points to the triangles; for a cell
  // no triangle crosses (bound > 0), whether it is inside (1) or outside (-1); 0: crossed or unset.
  std::vector<double> clearance_;
  std::vector<signed char> side_;
  mutable std::vector<std::uint32_t> scratch_, stamp_;
  mutable std::uint32_t stamp_now_ = 0;
};

// Compressed lists: for each cell of the grid, the items whose box (lo, hi) meets it.
template <class BoxOf>
void build_cells(const CellGrid& grid, std::size_t n_items, BoxOf box_of, std::vector<std::uint32_t>& start,
                 std::vector<std::uint32_t>& items) {
  start.assign(grid.cell_count() + 1, 0);
  for (std::size_t i = 0; i < n_items; ++i) {
    const auto [lo, hi] = box_of(i);
    grid.for_each_cell(lo, hi, [&](std::size_t c) { ++start[c + 1]; });
  }
  for (std::size_t c = 0; c < grid.cell_count(); ++c) start[c + 1] += start[c];
  items.assign(start.back(), 0);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n_items; ++i) {
    const auto [lo, hi] = box_of(i);
    grid.for_each_cell(lo, hi, [&](std::size_t c) { items[fill[c]++] = static_cast<std::uint32_t>(i); });
  }
}

// The bounding box of the points, padded by `pad` on every side.
std::pair<Vec3, Vec3> padded_box(std::initializer_list<Vec3> points, double pad);

}  // namespace cdem::packing
