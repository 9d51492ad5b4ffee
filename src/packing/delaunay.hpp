// The 3D Delaunay triangulation of a point set (CGAL; the only file that includes CGAL).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace cdem::packing {

// The finite cells, each as its four point indices in increasing order; cells sorted.
std::vector<std::array<std::uint32_t, 4>> delaunay_cells(const std::vector<Vec3>& points);

}  // namespace cdem::packing
