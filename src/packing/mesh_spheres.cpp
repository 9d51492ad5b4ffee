#include "packing/mesh_spheres.hpp"

#include <algorithm>
#include <vector>

namespace cdem::packing {

void add_node_spheres(SphereGrid& grid, const TetMesh& mesh, const MeshInfo& info, const RadiusBounds& r) {
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    const double shortest = info.node_shortest_edge[n];
    if (shortest <= 0) continue;  // not a node of any tet
    grid.add({mesh.nodes[n], std::clamp(0.25 * shortest, r.rmin, r.rmax)});
  }
}

std::size_t add_edge_spheres(SphereGrid& grid, const TetMesh& mesh, const MeshInfo& info, const RadiusBounds& r,
                             Uniform& uniform) {
  std::size_t draws = 0;
  for (const auto& e : info.edges) {
    const Vec3& a = mesh.nodes[e[0]];
    const Vec3& b = mesh.nodes[e[1]];
    double radius = norm(b - a) / 8.0;
    if (radius < r.rmin) {
      radius = r.rmin;
    } else if (radius > r.rmax) {
      radius = uniform(r.rmean, r.rmax);
      ++draws;
    }
    grid.add({(a + b) * 0.5, radius});
  }
  return draws;
}

std::size_t remove_overlaps(SphereGrid& grid, double rmin) {
  std::size_t deleted = 0;
  std::vector<std::uint32_t> partners;
  for (std::uint32_t i = 0; i < grid.ids(); ++i) {
    if (!grid.alive(i)) continue;
    partners.clear();
    grid.for_each_near(grid.ball(i).c, grid.ball(i).r, [&](std::uint32_t j) {
      if (j > i) partners.push_back(j);
    });
    std::sort(partners.begin(), partners.end());
    for (std::uint32_t j : partners) {
      Ball a = grid.ball(i), b = grid.ball(j);
      const double d = norm(a.c - b.c);
      if (d >= a.r + b.r) continue;
      const double f = d / (a.r + b.r);
      const bool a_small = a.r * f < rmin, b_small = b.r * f < rmin;
      if (a_small || b_small) {
        // Delete the one that falls below rmin (the smaller if both do): the other needs no shrinking.
        const bool drop_a = a_small && (!b_small || a.r < b.r);
        grid.remove(drop_a ? i : j);
        ++deleted;
        if (drop_a) break;
        continue;
      }
      a.r *= f;
      b.r *= f;
      grid.update(i, a);
      grid.update(j, b);
    }
  }
  return deleted;
}

}  // namespace cdem::packing
