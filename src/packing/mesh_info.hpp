// What the packing needs to know about a tet mesh (MODEL.md 3, step 1): unique edges and faces,
// the boundary faces oriented outward, the shortest edge at each node, the mean edge length L
// and the volume. Private to the packing; the geometry stage may later provide the same.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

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

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);  // signed

// Throws InputError if the mesh has no tet, an index out of range, or a tet that is not
// positively oriented, or if a face is shared by more than two tets.
MeshInfo analyse_mesh(const TetMesh& mesh);

}  // namespace cdem::packing
