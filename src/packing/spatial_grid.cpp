#include "packing/spatial_grid.hpp"

#include <algorithm>
#include <numbers>

namespace cdem::packing {

SphereGrid::SphereGrid(const Vec3& lo, const Vec3& hi, double cell) : grid_(lo, hi, cell) {
  cells_.resize(grid_.cell_count());
}

std::uint32_t SphereGrid::add(const Ball& b) {
  const auto id = static_cast<std::uint32_t>(balls_.size());
  balls_.push_back(b);
  alive_.push_back(1);
  const std::size_t c = grid_.index_of(b.c);
  cell_of_.push_back(c);
  cells_[c].push_back(id);
  ++alive_count_;
  max_radius_ = std::max(max_radius_, b.r);
  return id;
}

void SphereGrid::unlink(std::uint32_t id) {
  auto& cell = cells_[cell_of_[id]];
  cell.erase(std::find(cell.begin(), cell.end(), id));  // keeps the order of the others
}

void SphereGrid::remove(std::uint32_t id) {
  if (!alive_[id]) return;
  unlink(id);
  alive_[id] = 0;
  --alive_count_;
}

void SphereGrid::update(std::uint32_t id, const Ball& b) {
  const std::size_t c = grid_.index_of(b.c);
  if (c != cell_of_[id]) {
    unlink(id);
    cell_of_[id] = c;
    cells_[c].push_back(id);
  }
  balls_[id] = b;
  max_radius_ = std::max(max_radius_, b.r);
}

bool SphereGrid::overlaps(const Ball& b, double tol, std::uint32_t except) const {
  const double ext = b.r + max_radius_;
  const Vec3 e{ext, ext, ext};
  bool hit = false;
  grid_.for_each_cell(b.c - e, b.c + e, [&](std::size_t c) {
    if (hit) return;
    for (std::uint32_t id : cells_[c]) {
      if (id == except) continue;
      const Ball& o = balls_[id];
      const double d = b.r + o.r - tol;
      if (d > 0 && norm2(b.c - o.c) < d * d) {
        hit = true;
        return;
      }
    }
  });
  return hit;
}

SpherePacking SphereGrid::packing() const {
  SpherePacking p;
  p.centre.reserve(alive_count_);
  p.radius.reserve(alive_count_);
  for (std::size_t i = 0; i < balls_.size(); ++i)
    if (alive_[i]) {
      p.centre.push_back(balls_[i].c);
      p.radius.push_back(balls_[i].r);
    }
  return p;
}

double SphereGrid::solid_volume() const {
  double v = 0;
  for (std::size_t i = 0; i < balls_.size(); ++i)
    if (alive_[i]) v += balls_[i].r * balls_[i].r * balls_[i].r;
  return 4.0 / 3.0 * std::numbers::pi * v;
}

}  // namespace cdem::packing
