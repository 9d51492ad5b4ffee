#include "packing/placement.hpp"

#include <algorithm>
#include <cmath>

#include "packing/tangent_sphere.hpp"

namespace cdem::packing {

std::vector<std::array<int, 4>> contact_combinations(int n, int limit) {
  std::vector<std::array<int, 4>> out;
  for (int i = 2; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (static_cast<int>(out.size()) >= limit) return out;
      out.push_back({0, 1, i, j});
    }
  return out;
}

void Placer::neighbours(const Vec3& p, std::vector<Neighbour>& out) const {
  const auto by_gap = [](const Neighbour& a, const Neighbour& b) {
    if (a.gap != b.gap) return a.gap < b.gap;
    if (a.is_virtual != b.is_virtual) return a.is_virtual;
    return a.id < b.id;
  };
  // Every real sphere within reach, kept sorted for the overlap checks of check().
  // A first look within rmax usually finds more than `nearest` spheres: then the nearest ones are
  // among them, exactly as if all within reach had been gathered.
  query_ = p;
  for (const double reach : {std::min(rules_.rmax, rules_.reach), rules_.reach}) {
    local_reach_ = reach;
    local_.clear();
    grid_.for_each_near(p, reach, [&](std::uint32_t id) {
      const Ball& b = grid_.ball(id);
      local_.push_back({b, norm(p - b.c) - b.r, id, false});
    });
    if (local_.size() >= static_cast<std::size_t>(rules_.nearest)) break;
  }
  std::sort(local_.begin(), local_.end(), by_gap);
  domain_.virtual_near(p, rules_.reach, virtual_);
  out.clear();
  std::vector<Neighbour>& rest = head_;  // the virtual spheres that do not go first
  rest.clear();
  for (const VirtualNeighbour& v : virtual_) {
    const Neighbour n{v.ball, v.gap, v.face, true};
    if (v.gap <= rules_.virtual_first)
      out.push_back(n);  // first (virtual_ is sorted by gap)
    else
      rest.push_back(n);
  }
  const auto nearest = static_cast<std::size_t>(rules_.nearest);
  std::size_t i = 0, j = 0;  // merge the sorted real and remaining virtual spheres
  while (out.size() < nearest && (i < local_.size() || j < rest.size())) {
    if (j == rest.size() || (i < local_.size() && by_gap(local_[i], rest[j])))
      out.push_back(local_[i++]);
    else
      out.push_back(rest[j++]);
  }
  if (out.size() > nearest) out.resize(nearest);
}

bool Placer::overlaps(const Ball& b) const {
  // A sphere j overlapping b has gap_j(query) < |b.c - query| + b.r; local_ holds every sphere
  // with gap_j(query) <= local_reach_, sorted by that gap.
  const double bound = norm(b.c - query_) + b.r;
  if (bound > local_reach_) return grid_.overlaps(b, rules_.tol);
  for (const Neighbour& n : local_) {
    if (n.gap >= bound) break;
    const double d = b.r + n.ball.r - rules_.tol;
    if (d > 0 && norm2(b.c - n.ball.c) < d * d) return true;
  }
  return false;
}

Verdict Placer::check(Ball& b, const std::array<const Neighbour*, 4>& four) const {
  if (!(b.r >= rules_.rmin && b.r <= rules_.rmax)) return Verdict::radius;
  for (const VirtualNeighbour& v : virtual_)
    if (gap(b, v.ball) < -rules_.tol) return Verdict::overlap;
  if (overlaps(b)) return Verdict::overlap;
  bool touching = false, near = false;
  for (const Neighbour* n : four) {
    const double g = gap(b, n->ball);
    touching = touching || std::abs(g) <= rules_.tol;
    near = near || g <= rules_.gap_max;
  }
  if (!touching) return Verdict::no_touch;
  if (!near) return Verdict::too_far;
  // The virtual spheres only approximate the boundary planes: fit the sphere exactly inside.
  if (!domain_.fit_inside(b, rules_.tol)) return Verdict::outside;
  if (!(b.r >= rules_.rmin)) return Verdict::radius;
  return Verdict::accepted;
}

std::optional<Ball> Placer::four_contact(const Vec3& p) {
  neighbours(p, near_);
  const int n = static_cast<int>(near_.size());
  if (n < 4) {
    ++counters.no_neighbours;
    return std::nullopt;
  }
  bool any_solution = false;
  int tried = 0;
  for (int i = 2; i < n && tried < rules_.combinations; ++i)
    for (int j = i + 1; j < n && tried < rules_.combinations; ++j, ++tried) {
      const std::array<const Neighbour*, 4> four{&near_[0], &near_[1], &near_[i], &near_[j]};
      if (four[0]->is_virtual && four[1]->is_virtual && four[2]->is_virtual && four[3]->is_virtual) continue;
      const TangentSolutions sol = tangent_spheres({four[0]->ball, four[1]->ball, four[2]->ball, four[3]->ball});
      for (int s = 0; s < sol.count; ++s) {
        any_solution = true;
        Ball b = sol.ball[s];
        const Verdict v = check(b, four);
        ++counters.verdicts[static_cast<std::size_t>(v)];
        if (v == Verdict::accepted) return b;
      }
    }
  if (!any_solution) ++counters.no_solution;
  return std::nullopt;
}

std::optional<Ball> Placer::grow(const Vec3& p) const {
  if (!domain_.contains(p)) return std::nullopt;
  double r = rules_.rmax;
  grid_.for_each_near(p, r, [&](std::uint32_t id) {
    const Ball& o = grid_.ball(id);
    r = std::min(r, norm(p - o.c) - o.r);
  });
  if (const auto nb = domain_.nearest_boundary(p, r)) r = std::min(r, nb->distance);
  if (!(r >= rules_.rmin)) return std::nullopt;
  return Ball{p, r};
}

bool Placer::place(const Vec3& p, bool fallback) {
  ++counters.trials;
  std::optional<Ball> b = four_contact(p);
  if (!b && fallback) {
    b = grow(p);
    if (b) ++counters.grown;
  }
  if (!b) return false;
  grid_.add(*b);
  ++counters.placed;
  return true;
}

}  // namespace cdem::packing
