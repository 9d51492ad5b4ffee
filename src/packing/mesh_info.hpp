// What the packing needs to know about a tet mesh (docs/model.md 3, step 1), gathered once: unique
// edges and faces, the boundary faces oriented outward, the shortest edge at each node, the mean
// edge length L and the volume. All but the face list come from the geometry stage's topology.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/mesh_topology.hpp"
#include "geometry/tet_mesh.hpp"

namespace cdem::packing {

struct MeshInfo {
  std::vector<std::array<std::uint32_t, 2>> edges;  // unique, a < b, sorted
  std::vector<std::array<std::uint32_t, 3>> faces;  // unique triangles, sorted node triples
  std::vector<BoundaryFace> boundary;               // faces owned by one tet, normal outward
  std::vector<double> node_shortest_edge;           // per node (0 for a node in no tet)
  double mean_edge = 0;                             // L, over the unique edges (m)
  double volume = 0;                                // sum of the tet volumes (m^3)
  Vec3 lo, hi;                                      // bounding box of the nodes used by tets
};

inline double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {  // signed
  return tet_signed_volume(a, b, c, d);
}

// Throws InputError for a mesh check_tet_mesh refuses (no tet, an index out of range, a tet not
// positively oriented, a face shared by more than two tets, ...).
MeshInfo analyse_mesh(const TetMesh& mesh);

}  // namespace cdem::packing
