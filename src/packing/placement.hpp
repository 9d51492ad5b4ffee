// Four-contact placement (docs/model.md 3, step 6): at a trial point, find a sphere tangent to four
// neighbours (real spheres, or virtual boundary spheres, which come first) and keep the first
// one that passes the acceptance rules.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "packing/domain.hpp"
#include "packing/spatial_grid.hpp"

namespace cdem::packing {

struct PlacementRules {
  double rmin = 0, rmax = 0;
  double tol = 0;            // overlap (and "truly touching") tolerance, m
  double gap_max = 0;        // a solution whose four gaps all exceed this is rejected, m
  double reach = 0;          // neighbours: surface within this distance of the trial point, m
  double virtual_first = 0;  // virtual spheres this close to the trial point go first, m
  int nearest = 9;           // combinations are drawn from this many nearest neighbours
  int combinations = 15;     // at most this many, all containing the two nearest (a combination of
                             // four virtual spheres is skipped: it is counted, but not solved)
};

struct Neighbour {
  Ball ball;
  double gap = 0;  // from the trial point to its surface
  std::uint32_t id = 0;  // sphere id, or boundary face for a virtual sphere
  bool is_virtual = false;
};

enum class Verdict { accepted, radius, outside, overlap, no_touch, too_far };

struct PlacementCounters {
  std::size_t trials = 0, placed = 0, no_neighbours = 0, no_solution = 0, grown = 0;
  std::array<std::size_t, 6> verdicts{};  // by Verdict, over all candidate solutions
};

class Placer {
 public:
  Placer(SphereGrid& grid, const Domain& domain, const PlacementRules& rules)
      : grid_(grid), domain_(domain), rules_(rules) {}

  // The neighbours of p: virtual spheres within rules.virtual_first first (by gap), then the
  // others by (gap, id), truncated to rules.nearest.
  void neighbours(const Vec3& p, std::vector<Neighbour>& out) const;

  // The acceptance rules of step 6, in order: rmin <= r <= rmax; no overlap beyond tol with a
  // real sphere or with the virtual spheres of the last neighbours() query; at least one of the
  // four truly touching (|gap| <= tol); not all four gaps larger than gap_max. Then, since the
  // virtual spheres only approximate the boundary planes, b is fitted exactly inside the boundary
  // (push-and-shrink of step 10; it stays inside the accepted sphere, so no overlap appears):
  // rejected if its centre is outside the domain or it falls below rmin.
  Verdict check(Ball& b, const std::array<const Neighbour*, 4>& four) const;

  // Step 6 at p: the accepted sphere, if any (nothing is inserted).
  std::optional<Ball> four_contact(const Vec3& p);
  // Fallback of step 11: the sphere at p grown until it touches its nearest neighbour or the
  // boundary (at most rmax); kept only if at least rmin.
  std::optional<Ball> grow(const Vec3& p) const;

  // Tries p and inserts the sphere found; with `fallback`, grow() is tried when step 6 fails.
  bool place(const Vec3& p, bool fallback);

  const PlacementRules& rules() const { return rules_; }
  // The outcome of place(p) depends only on the spheres with a centre within this distance of p:
  // an accepted sphere touches a real neighbour whose surface is within `reach` of p, so its
  // centre is within reach + 3 rmax of p; its overlap check sees centres within 2 rmax of its own.
  double influence_radius() const { return rules_.reach + 5 * rules_.rmax; }
  PlacementCounters counters;

 private:
  SphereGrid& grid_;
  const Domain& domain_;
  PlacementRules rules_;
  bool overlaps(const Ball& b) const;  // with a real sphere, beyond tol

  std::vector<Neighbour> near_;
  // The last neighbours() query: its point, all real spheres within reach sorted by gap, and
  // the virtual spheres; check() is relative to it.
  mutable Vec3 query_;
  mutable double local_reach_ = 0;
  mutable std::vector<Neighbour> local_;
  mutable std::vector<VirtualNeighbour> virtual_;
  mutable std::vector<Neighbour> head_;
};

// The combinations of step 6: 4-subsets of {0..n-1} containing 0 and 1, in lexicographic order,
// at most `limit` of them.
std::vector<std::array<int, 4>> contact_combinations(int n, int limit);

}  // namespace cdem::packing
