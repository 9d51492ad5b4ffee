// Small deterministic packings for tests: a jittered face-centred cubic lattice of spheres.
#pragma once
#include <cstdint>
#include <random>

#include "packing/sphere_packing.hpp"

namespace cdem::testing {

// n_x * n_y * n_z cubic cells of side `spacing`, 4 sites each; centres jittered by up to
// `jitter` * spacing; radii drawn in [r_min, r_max] (equal when r_min == r_max).
inline SpherePacking fcc_packing(int n_x, int n_y, int n_z, double spacing, double r_min, double r_max,
                                 double jitter, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };  // portable [0, 1)
  const Vec3 sites[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  SpherePacking p;
  for (int i = 0; i < n_x; ++i)
    for (int j = 0; j < n_y; ++j)
      for (int k = 0; k < n_z; ++k)
        for (const Vec3& s : sites) {
          Vec3 c = (Vec3{double(i), double(j), double(k)} + s) * spacing;
          for (int d = 0; d < 3; ++d) c[d] += jitter * spacing * (2 * uniform() - 1);
          p.centre.push_back(c);
          p.radius.push_back(r_min + (r_max - r_min) * uniform());
        }
  return p;
}

}  // namespace cdem::testing
