// CGAL compiles slowly: every CGAL include of the project is in this one file.
#include "packing/delaunay.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <utility>

namespace cdem::packing {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
using CellBase = CGAL::Delaunay_triangulation_cell_base_3<Kernel>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
}  // namespace

std::vector<std::array<std::uint32_t, 4>> delaunay_cells(const std::vector<Vec3>& points) {
  std::vector<std::pair<Kernel::Point_3, std::uint32_t>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(Kernel::Point_3(points[i].x, points[i].y, points[i].z), static_cast<std::uint32_t>(i));
  std::vector<std::array<std::uint32_t, 4>> cells;
  if (points.size() < 4) return cells;
  const Delaunay dt(input.begin(), input.end());  // spatially sorted with a fixed seed: reproducible
  cells.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    std::array<std::uint32_t, 4> ids{c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(),
                                     c->vertex(3)->info()};
    std::sort(ids.begin(), ids.end());
    cells.push_back(ids);
  }
  std::sort(cells.begin(), cells.end());
  return cells;
}

}  // namespace cdem::packing
