// Densification (docs/model.md 3, step 11): triangulate the sphere centres (Delaunay), take the
// voids of the Delaunay tets (tet volume less the four sphere sectors) larger than a fraction of
// an rmin sphere, largest first, and place a sphere in each by four-contact placement (fallback:
// grow a sphere at the void's point until it touches its nearest neighbour). Repeat.
#pragma once
#include <cstddef>
#include <vector>

#include "packing/placement.hpp"

namespace cdem::packing {

struct DensifyOptions {
  int max_passes = 20;
  double min_void = 0;        // m^3
  bool fallback = true;
  bool skip_unchanged = true;      // remember failed voids (an exact shortcut)
  // Targets, checked after every sphere added: the densification stops at the first sphere that
  // reaches one of them (the voids of a pass are taken largest first).
  std::size_t target_count = 0;          // this many spheres (0: no target)
  double target_compactness = 0;         // this solid fraction in the probe (0, or a probe of radius 0: none)
  double target_volume_compactness = 0;  // this solid fraction of the whole domain (0: no target)
  Ball probe;                            // where target_compactness is measured
  double volume = 0;                     // of the domain, m^3 (for target_volume_compactness)
};

struct DensifyPass {
  std::size_t voids = 0, added = 0;
  std::size_t skipped = 0;  // voids whose earlier failure still holds (nothing added near them)
};

std::vector<DensifyPass> densify(SphereGrid& grid, Placer& placer, const DensifyOptions& options);

// The trial point of a void: the centre of the smallest sphere tangent to the four spheres if it
// lies inside their tet, else the tet's centroid.
Vec3 void_point(const std::array<Ball, 4>& s);

// The solid fraction inside the probe sphere (exact sphere-sphere intersections).
double probe_compactness(const SphereGrid& grid, const Ball& probe);

}  // namespace cdem::packing
