#include "packing/side_cells.hpp"

#include <array>
#include <cmath>
#include <deque>

namespace cdem::packing {

// A cell whose centre is farther from the surface than half its diagonal is not crossed. Those
// within `look` of the surface take the sign of their centre's distance; the deeper ones that of
// the cells around them: two neighbouring cells that the surface does not cross are on the same
// side (the segment between their centres stays in them), and every region of such cells borders
// a crossed cell, whose neighbours are within look. A region left unknown (no surface in the
// grid) is outside.
SideCells::SideCells(const SurfaceTree& surface, const Vec3& lo, const Vec3& hi, double cell) : grid_(lo, hi, cell) {
  const double h = grid_.cell_size(), half_diagonal = 0.5 * std::sqrt(3.0) * h, look = 2.5 * h;
  side_.assign(grid_.cell_count(), 0);
  std::vector<char> crossed(grid_.cell_count(), 0);
  std::deque<std::array<int, 3>> known;
  for (int k = 0; k < grid_.cells(2); ++k)
    for (int j = 0; j < grid_.cells(1); ++j)
      for (int i = 0; i < grid_.cells(0); ++i) {
        const std::size_t idx = grid_.index(i, j, k);
        const auto n = surface.nearest(grid_.cell_centre(i, j, k), look);
        if (!n) continue;
        if (std::abs(n->distance) <= half_diagonal) {
          crossed[idx] = 1;
          continue;
        }
        side_[idx] = n->distance < 0 ? 1 : -1;
        known.push_back({i, j, k});
      }
  while (!known.empty()) {
    const auto [i, j, k] = known.front();
    known.pop_front();
    const signed char s = side_[grid_.index(i, j, k)];
    constexpr std::array<std::array<int, 3>, 6> kFaceNeighbours{
        {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
    for (const auto& [di, dj, dk] : kFaceNeighbours) {
      const int a = i + di, b = j + dj, c = k + dk;
      if (a < 0 || b < 0 || c < 0 || a >= grid_.cells(0) || b >= grid_.cells(1) || c >= grid_.cells(2)) continue;
      const std::size_t idx = grid_.index(a, b, c);
      if (!crossed[idx] && side_[idx] == 0) {
        side_[idx] = s;
        known.push_back({a, b, c});
      }
    }
  }
  for (std::size_t idx = 0; idx < side_.size(); ++idx)
    if (!crossed[idx] && side_[idx] == 0) side_[idx] = -1;
}

}  // namespace cdem::packing
