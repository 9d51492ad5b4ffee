// A closed triangulated surface: the specimen's true surface (a fine triangulation of its CAD
// surfaces, geometry/cad_surface.hpp) or the boundary of its tet mesh. Oriented outward, with the
// angle-weighted pseudo-normals that give a distance to it its sign (Baerentzen & Aanaes 2005,
// "Signed distance computation using the angle weighted pseudonormal", IEEE TVCG 11(3)): a point
// p is outside exactly when (p - q) . N > 0, q the point of the surface nearest p and N the
// pseudo-normal of the face, edge or vertex holding q. This holds at the sharp edges and corners
// too, where the normal of the nearest face alone can give the wrong sign.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "geometry/point_triangle.hpp"
#include "geometry/tet_mesh.hpp"

namespace cdem {

struct SurfaceMesh {
  std::vector<Vec3> nodes;                              // m
  std::vector<std::array<std::uint32_t, 3>> triangles;  // (n1 - n0) x (n2 - n0) points out of the solid
  bool empty() const { return triangles.empty(); }
};

// The boundary faces of a tet mesh, outward, on the mesh's nodes.
SurfaceMesh boundary_surface(const TetMesh& mesh);

// For each triangle, the triangle across each of its edges, in the order ab, ac, bc (that of
// TriangleFeature). Throws InputError naming `source` when the surface is not closed and
// manifold: an edge not shared by exactly two triangles, or a triangle with a repeated node.
std::vector<std::array<std::uint32_t, 3>> edge_neighbours(const SurfaceMesh& surface, const std::string& source);

// Orients every triangle outward: consistently across the shared edges of each connected piece,
// then each piece by how deep other pieces nest it (the outer boundary of the solid encloses a
// positive volume, the boundary of a cavity in it a negative one). Throws as edge_neighbours.
void orient_outward(SurfaceMesh& surface, const std::string& source);

// The volume the surface encloses (divergence theorem), m^3: positive when oriented outward.
double enclosed_volume(const SurfaceMesh& surface);

// The winding number of the closed surface around p: 1 inside, 0 outside (solid angles of the
// triangles, Van Oosterom & Strackee 1983, IEEE Trans. Biomed. Eng. 30(2)).
double winding_number(const SurfaceMesh& surface, const Vec3& p);

// The pseudo-normals of one triangle's vertices and edges (unit; its face normal is its own).
struct PseudoNormals {
  std::array<Vec3, 3> vertex;  // a, b, c: the normals of the triangles around it, weighted by their angle there
  std::array<Vec3, 3> edge;    // ab, ac, bc: the sum of the normals of the two triangles sharing it
};

// Those of every triangle of a surface oriented outward. Throws as edge_neighbours.
std::vector<PseudoNormals> pseudo_normals(const SurfaceMesh& surface, const std::string& source);

// The pseudo-normal for the part of the triangle (face normal `face`) that holds the nearest point.
inline Vec3 pseudo_normal(const PseudoNormals& n, const Vec3& face, TriangleFeature f) {
  switch (f) {
    case TriangleFeature::vertex_a: return n.vertex[0];
    case TriangleFeature::vertex_b: return n.vertex[1];
    case TriangleFeature::vertex_c: return n.vertex[2];
    case TriangleFeature::edge_ab: return n.edge[0];
    case TriangleFeature::edge_ac: return n.edge[1];
    case TriangleFeature::edge_bc: return n.edge[2];
    case TriangleFeature::inside: break;
  }
  return face;
}

}  // namespace cdem
