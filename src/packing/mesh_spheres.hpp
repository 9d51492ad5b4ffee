// The spheres that come straight from the mesh (docs/model.md 3, steps 3-5): one on every node, one on
// every edge midpoint, then the removal of their overlaps.
#pragma once
#include <cstddef>

#include "packing/mesh_info.hpp"
#include "core/random.hpp"
#include "packing/spatial_grid.hpp"

namespace cdem::packing {

struct RadiusBounds {
  double rmin = 0, rmean = 0, rmax = 0;
};

// Step 3: radius a quarter of the shortest edge at the node, clamped to [rmin, rmax].
void add_node_spheres(SphereGrid& grid, const TetMesh& mesh, const MeshInfo& info, const RadiusBounds& r);

// Step 4: radius edge/8, raised to rmin; above rmax it is drawn in [rmean, rmax].
// Returns the number of radii drawn.
std::size_t add_edge_spheres(SphereGrid& grid, const TetMesh& mesh, const MeshInfo& info, const RadiusBounds& r,
                             Uniform& uniform);

// Step 5: each overlapping pair, in id order, is shrunk by a common factor until it only touches.
// A sphere that would fall below rmin is deleted instead, and its partner keeps its radius.
// Shrinking never creates an overlap, so one pass leaves none. Returns the number deleted.
std::size_t remove_overlaps(SphereGrid& grid, double rmin);

}  // namespace cdem::packing
