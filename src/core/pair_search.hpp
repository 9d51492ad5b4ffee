// Neighbour pairs of a set of spheres, found with a k-d tree (nanoflann). Shared by the assembly
// (links within lambda (Ra + Rb)) and the solver (Verlet list of contact candidates).
#pragma once
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/vec3.hpp"

namespace cdem {

struct SpherePair {
  std::uint32_t a, b;  // a < b
  double distance;
};

// Which pairs to keep (a < b); an empty filter keeps all.
using PairFilter = std::function<bool(std::uint32_t a, std::uint32_t b)>;

// Every pair with D <= scale (Ra + Rb) + pad that `keep` keeps, sorted by (a, b): deterministic.
// r_max: the largest radius the search allows for (0: the largest of `radii`); a part of a larger
// set passes the whole set's, so that it finds the same pairs as the whole.
std::vector<SpherePair> sphere_pairs_within(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                                            double scale, double pad, double r_max = 0,
                                            const PairFilter& keep = {});

}  // namespace cdem

namespace cdem {

// For each query point q, the indices of the target points within reach[q] of it, ascending.
std::vector<std::vector<std::uint32_t>> points_within(const std::vector<Vec3>& targets,
                                                      const std::vector<Vec3>& queries,
                                                      const std::vector<double>& reach);

}  // namespace cdem
