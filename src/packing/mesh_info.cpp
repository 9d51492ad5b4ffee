#include "packing/mesh_info.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace cdem::packing {

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(b - a, cross(c - a, d - a)) / 6.0;
}

namespace {

struct FaceEntry {
  std::array<std::uint32_t, 3> key;  // sorted
  std::uint32_t tet;
  int opposite;  // local index of the tet's vertex not on the face
  bool operator<(const FaceEntry& o) const { return key != o.key ? key < o.key : tet < o.tet; }
};

}  // namespace

MeshInfo analyse_mesh(const TetMesh& mesh) {
  if (mesh.tets.empty()) throw InputError("tet mesh: no tetrahedra");
  const std::size_t n_nodes = mesh.nodes.size();
  MeshInfo info;
  info.node_shortest_edge.assign(n_nodes, std::numeric_limits<double>::infinity());
  constexpr double inf = std::numeric_limits<double>::infinity();
  info.lo = {inf, inf, inf};
  info.hi = {-inf, -inf, -inf};

  std::vector<FaceEntry> entries;
  entries.reserve(mesh.tets.size() * 4);
  info.edges.reserve(mesh.tets.size() * 6);
  for (std::uint32_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& v = mesh.tets[t];
    for (std::uint32_t id : v)
      if (id >= n_nodes)
        throw InputError("tet mesh: tet " + std::to_string(t) + " names node " + std::to_string(id) + " of " +
                         std::to_string(n_nodes));
    const double vol = tet_volume(mesh.nodes[v[0]], mesh.nodes[v[1]], mesh.nodes[v[2]], mesh.nodes[v[3]]);
    if (!(vol > 0)) throw InputError("tet mesh: tet " + std::to_string(t) + " is not positively oriented (volume " +
                                     std::to_string(vol) + ")");
    info.volume += vol;
    for (int a = 0; a < 4; ++a) {
      const Vec3& p = mesh.nodes[v[a]];
      for (int d = 0; d < 3; ++d) {
        info.lo[d] = std::min(info.lo[d], p[d]);
        info.hi[d] = std::max(info.hi[d], p[d]);
      }
      for (int b = a + 1; b < 4; ++b) info.edges.push_back({std::min(v[a], v[b]), std::max(v[a], v[b])});
      std::array<std::uint32_t, 3> key{};
      int n = 0;
      for (int b = 0; b < 4; ++b)
        if (b != a) key[n++] = v[b];
      std::sort(key.begin(), key.end());
      entries.push_back({key, t, a});
    }
  }

  std::sort(info.edges.begin(), info.edges.end());
  info.edges.erase(std::unique(info.edges.begin(), info.edges.end()), info.edges.end());
  double total = 0;
  for (const auto& e : info.edges) {
    const double len = norm(mesh.nodes[e[1]] - mesh.nodes[e[0]]);
    total += len;
    for (std::uint32_t id : e) info.node_shortest_edge[id] = std::min(info.node_shortest_edge[id], len);
  }
  info.mean_edge = total / static_cast<double>(info.edges.size());
  for (double& s : info.node_shortest_edge)
    if (s == inf) s = 0;

  std::sort(entries.begin(), entries.end());
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i + 1;
    while (j < entries.size() && entries[j].key == entries[i].key) ++j;
    if (j - i > 2) throw InputError("tet mesh: a face is shared by more than two tets (non-manifold mesh)");
    info.faces.push_back(entries[i].key);
    if (j - i == 1) {  // boundary face: orient it away from the opposite vertex
      const FaceEntry& f = entries[i];
      const auto& v = mesh.tets[f.tet];
      std::array<std::uint32_t, 3> tri{};
      int n = 0;
      for (int b = 0; b < 4; ++b)
        if (b != f.opposite) tri[n++] = v[b];
      const Vec3& a = mesh.nodes[tri[0]];
      const Vec3 normal = cross(mesh.nodes[tri[1]] - a, mesh.nodes[tri[2]] - a);
      if (dot(normal, mesh.nodes[v[f.opposite]] - a) > 0) std::swap(tri[1], tri[2]);
      info.boundary.push_back({tri, f.tet});
    }
    i = j;
  }
  return info;
}

}  // namespace cdem::packing
