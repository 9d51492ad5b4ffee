// Small tetrahedral meshes for the packing tests, with no mesher: a box of n_x * n_y * n_z cells,
// each split into the 6 tets of Kuhn's triangulation around its main diagonal (conforming across
// cells), optionally with the nodes jittered (boundary nodes only within their boundary face,
// edge or corner, so the box stays a box).
#pragma once
#include <array>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "geometry/tet_mesh.hpp"

namespace cdem::testing {

inline TetMesh box_tet_mesh(const Vec3& size, std::array<int, 3> cells, double jitter = 0, std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };  // portable [0, 1)
  const int nx = cells[0], ny = cells[1], nz = cells[2];
  const Vec3 h{size.x / nx, size.y / ny, size.z / nz};
  TetMesh m;
  auto node = [&](int i, int j, int k) { return static_cast<std::uint32_t>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const int idx[3] = {i, j, k};
        const int n[3] = {nx, ny, nz};
        Vec3 p{i * h.x, j * h.y, k * h.z};
        for (int d = 0; d < 3; ++d) {
          const double u = 2 * uniform() - 1;  // drawn for every node and axis: the sequence is fixed
          if (idx[d] > 0 && idx[d] < n[d]) p[d] += jitter * h[d] * u;
        }
        m.nodes.push_back(p);
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& perm : perms) {
          std::array<int, 3> at{i, j, k};
          std::array<std::uint32_t, 4> t{};
          t[0] = node(at[0], at[1], at[2]);
          for (int s = 0; s < 3; ++s) {
            ++at[perm[s]];
            t[s + 1] = node(at[0], at[1], at[2]);
          }
          auto volume = [&] {
            const Vec3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]], &d = m.nodes[t[3]];
            return dot(b - a, cross(c - a, d - a));
          };
          if (volume() < 0) std::swap(t[1], t[2]);
          if (!(volume() > 0)) throw std::runtime_error("box_tet_mesh: jitter too large, a tet inverted");
          m.tets.push_back(t);
        }
  return m;
}

}  // namespace cdem::testing
