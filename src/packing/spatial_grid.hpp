// The spheres being packed, in a uniform cell grid: insertion, removal, change of centre or
// radius, and neighbour queries. Ids are never reused; a removed sphere stays as a dead id, so
// the final packing (alive spheres in id order) depends only on the sequence of operations.
#pragma once
#include <cstdint>
#include <vector>

#include "packing/ball.hpp"
#include "packing/cell_grid.hpp"
#include "packing/sphere_packing.hpp"

namespace cdem::packing {

class SphereGrid {
 public:
  // `cell` about twice the largest radius keeps queries to 27 cells.
  SphereGrid(const Vec3& lo, const Vec3& hi, double cell);

  std::uint32_t add(const Ball& b);
  void remove(std::uint32_t id);
  void update(std::uint32_t id, const Ball& b);

  std::size_t ids() const { return balls_.size(); }
  std::size_t count() const { return alive_count_; }
  bool alive(std::uint32_t id) const { return alive_[id] != 0; }
  const Ball& ball(std::uint32_t id) const { return balls_[id]; }

  // Calls f(id) for every alive sphere whose surface is within `reach` of p
  // (|p - c| - r <= reach), in no particular order.
  template <class F>
  void for_each_near(const Vec3& p, double reach, F&& f) const {
    const double ext = reach + max_radius_;
    const Vec3 e{ext, ext, ext};
    grid_.for_each_cell(p - e, p + e, [&](std::size_t c) {
      for (std::uint32_t id : cells_[c]) {
        const Ball& b = balls_[id];
        const double d = reach + b.r;
        if (norm2(p - b.c) <= d * d) f(id);
      }
    });
  }

  // Does a sphere overlap b by more than tol (other than `except`)?
  bool overlaps(const Ball& b, double tol, std::uint32_t except = UINT32_MAX) const;

  SpherePacking packing() const;  // the alive spheres, in id order
  double solid_volume() const;    // sum of 4/3 pi r^3 over the alive spheres

 private:
  void unlink(std::uint32_t id);

  CellGrid grid_;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<Ball> balls_;
  std::vector<std::size_t> cell_of_;
  std::vector<char> alive_;
  std::size_t alive_count_ = 0;
  double max_radius_ = 0;  // largest radius ever stored (radii only shrink in place)
};

}  // namespace cdem::packing
