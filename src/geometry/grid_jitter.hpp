// The seed's part in a structured box mesh: without it every seed gives the same grid, the same
// packing and the same results, so a scatter over seeds would show nothing. Each node of the grid
// moves by a uniform random fraction of the cell along every axis on which it is not on a face of
// the box (a face node stays in its face, an edge node on its edge, a corner where it is).
#pragma once
#include <array>
#include <cstdint>

#include "geometry/tet_mesh.hpp"

namespace cdem {

// amplitude: the largest move along an axis, a fraction of the cell along it, in [0, 0.15] (the
// Kuhn tets of a cell have altitudes of at least 0.707 cell: two nodes closing by 2 sqrt(3) 0.15
// cell cannot invert one). `size` the box's, `cells` its cell counts.
void jitter_grid_nodes(TetMesh& mesh, const std::array<double, 3>& size, const std::array<long, 3>& cells,
                       double amplitude, std::uint64_t seed);

}  // namespace cdem
