#include "packing/mesh_info.hpp"

#include <algorithm>
#include <cmath>

namespace cdem::packing {

MeshInfo analyse_mesh(const TetMesh& mesh) {
  check_tet_mesh(mesh, "tet mesh");
  MeshInfo info;
  info.edges = unique_edges(mesh);
  info.boundary = boundary_faces(mesh);
  info.node_shortest_edge = shortest_incident_edge(mesh);
  for (double& s : info.node_shortest_edge)
    if (!std::isfinite(s)) s = 0;  // a node in no tet
  info.mean_edge = mean_edge_length(mesh);
  info.volume = total_volume(mesh);
  const BoundingBox box = bounding_box(mesh);
  info.lo = box.min;
  info.hi = box.max;
  info.faces.reserve(2 * mesh.tets.size() + info.boundary.size());
  for (const auto& t : mesh.tets)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> key{};
      for (int k = 0, n = 0; k < 4; ++k)
        if (k != skip) key[n++] = t[k];
      std::sort(key.begin(), key.end());
      info.faces.push_back(key);
    }
  std::sort(info.faces.begin(), info.faces.end());
  info.faces.erase(std::unique(info.faces.begin(), info.faces.end()), info.faces.end());
  return info;
}

}  // namespace cdem::packing
