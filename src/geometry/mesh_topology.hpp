// Plain functions over a TetMesh: volumes, edges, the boundary and the validity check. The mesher
// runs check_tet_mesh on everything it returns; the packing reads the rest.
//
// Every function here takes the mesh as TetMesh promises it: node indices in range and tets
// positively oriented. check_tet_mesh is the one that verifies this (and never assumes it).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "geometry/tet_mesh.hpp"

namespace cdem {

struct BoundingBox {
  Vec3 min, max;  // m
  Vec3 extent() const { return max - min; }
};

// The signed volume (b-a).((c-a)x(d-a))/6: positive when d lies on the side of the triangle
// (a,b,c) that its right-hand normal (b-a)x(c-a) points to.
inline double tet_signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(b - a, cross(c - a, d - a)) / 6.0;
}
double tet_volume(const TetMesh& mesh, std::size_t tet);  // signed, m^3
double total_volume(const TetMesh& mesh);                 // sum of the signed tet volumes, m^3

// Of the nodes that some tet uses (unused nodes are ignored); min = max = 0 for a mesh with no tets.
BoundingBox bounding_box(const TetMesh& mesh);

// The faces owned by a single tet, each oriented so that (n1-n0)x(n2-n0) points out of the mesh,
// ordered by owning tet and, within a tet, as the faces opposite its nodes 0, 1, 2, 3.
std::vector<BoundaryFace> boundary_faces(const TetMesh& mesh);

// Every edge once, as {smaller index, larger index}, sorted.
std::vector<std::array<std::uint32_t, 2>> unique_edges(const TetMesh& mesh);
double mean_edge_length(const TetMesh& mesh);  // over unique_edges; 0 without tets, m
// For each node, the length of its shortest incident edge (m); +infinity for a node no tet uses.
std::vector<double> shortest_incident_edge(const TetMesh& mesh);

// Throws InputError, with one message that names `source` (e.g. "specimen.file 'part.msh'") and
// says how to fix it, when the mesh is not a valid closed tetrahedral volume:
//   - it has no tets;
//   - a tet refers to a node that does not exist, or a node has a non-finite coordinate;
//   - a tet's volume is negative, zero or below 1e-12 of the mean tet volume (inverted or flat);
//   - a face is shared by more than two tets, or two tets sharing a face lie on the same side of
//     it (overlapping elements);
//   - the boundary is not closed: a boundary edge is not shared by exactly two boundary faces.
// Nodes that no tet uses are allowed.
void check_tet_mesh(const TetMesh& mesh, const std::string& source);

}  // namespace cdem
