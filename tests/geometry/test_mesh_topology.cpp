// mesh_topology: volumes, edges, outward boundary faces, and check_tet_mesh's refusals, on small
// hand-made meshes whose answers are known exactly.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "geometry/mesh_topology.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::input_error;

// Puts a tet's nodes in positive order.
void orient(TetMesh& m) {
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (tet_volume(m, t) < 0) std::swap(m.tets[t][2], m.tets[t][3]);
}

// The unit cube [0,1]^3 cut into six tets around its diagonal from corner 0 to corner 7 (Kuhn):
// corner i is (i & 1, i >> 1 & 1, i >> 2 & 1).
TetMesh kuhn_cube() {
  TetMesh m;
  for (int i = 0; i < 8; ++i) m.nodes.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)});
  const int axes[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : axes) {
    const std::uint32_t a = 1u << p[0], b = a | (1u << p[1]);
    m.tets.push_back({0, a, b, 7});
  }
  orient(m);
  return m;
}

TetMesh one_tet() {
  TetMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{0, 1, 2, 3}};
  return m;
}

TEST(MeshTopology, SignedVolumeOfTheUnitTet) {
  const TetMesh m = one_tet();
  EXPECT_DOUBLE_EQ(tet_volume(m, 0), 1.0 / 6);
  EXPECT_DOUBLE_EQ(tet_signed_volume(m.nodes[0], m.nodes[2], m.nodes[1], m.nodes[3]), -1.0 / 6);
}

TEST(MeshTopology, KuhnCubeVolumeEdgesAndBox) {
  const TetMesh m = kuhn_cube();
  for (std::size_t t = 0; t < m.tets.size(); ++t) EXPECT_NEAR(tet_volume(m, t), 1.0 / 6, 1e-15);
  EXPECT_NEAR(total_volume(m), 1.0, 1e-15);
  // 12 cube edges, 6 face diagonals, 1 main diagonal.
  const auto edges = unique_edges(m);
  ASSERT_EQ(edges.size(), 19u);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    EXPECT_LT(edges[i][0], edges[i][1]);
    if (i > 0) {
      EXPECT_LT(edges[i - 1], edges[i]);
    }
  }
  EXPECT_NEAR(mean_edge_length(m), (12 + 6 * std::sqrt(2.0) + std::sqrt(3.0)) / 19, 1e-15);
  for (double l : shortest_incident_edge(m)) EXPECT_DOUBLE_EQ(l, 1.0);
  const BoundingBox b = bounding_box(m);
  EXPECT_EQ(b.min, Vec3(0, 0, 0));
  EXPECT_EQ(b.max, Vec3(1, 1, 1));
  EXPECT_NO_THROW(check_tet_mesh(m, "cube"));
}

TEST(MeshTopology, BoundaryFacesPointOutwardAndCloseTheCube) {
  const TetMesh m = kuhn_cube();
  const auto faces = boundary_faces(m);
  ASSERT_EQ(faces.size(), 12u);  // two triangles on each side of the cube
  Vec3 area_sum;
  double divergence = 0;  // sum of (centroid . area vector) / 3 = volume
  const Vec3 centre(0.5, 0.5, 0.5);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const auto& f = faces[i];
    const Vec3 &a = m.nodes[f.nodes[0]], &b = m.nodes[f.nodes[1]], &c = m.nodes[f.nodes[2]];
    const Vec3 area = 0.5 * cross(b - a, c - a);
    const Vec3 centroid = (a + b + c) / 3;
    EXPECT_NEAR(norm(area), 0.5, 1e-15);
    EXPECT_GT(dot(area, centroid - centre), 0) << "face " << i << " points inward";
    // The face belongs to its tet: all three nodes are the tet's.
    for (std::uint32_t n : f.nodes) EXPECT_NE(std::find(m.tets[f.tet].begin(), m.tets[f.tet].end(), n), m.tets[f.tet].end());
    if (i > 0) {
      EXPECT_LE(faces[i - 1].tet, f.tet);
    }
    area_sum += area;
    divergence += dot(centroid, area) / 3;
  }
  EXPECT_NEAR(norm(area_sum), 0, 1e-15);
  EXPECT_NEAR(divergence, 1.0, 1e-15);
}

TEST(MeshTopology, OneTetIsItsOwnBoundary) {
  const TetMesh m = one_tet();
  const auto faces = boundary_faces(m);
  ASSERT_EQ(faces.size(), 4u);
  for (const auto& f : faces) {
    const Vec3 &a = m.nodes[f.nodes[0]], &b = m.nodes[f.nodes[1]], &c = m.nodes[f.nodes[2]];
    EXPECT_GT(dot(cross(b - a, c - a), (a + b + c) / 3 - Vec3(0.25, 0.25, 0.25)), 0);
    EXPECT_EQ(f.tet, 0u);
  }
  EXPECT_EQ(unique_edges(m).size(), 6u);
}

TEST(MeshTopology, UnusedNodesAreAllowedAndIgnored) {
  TetMesh m = one_tet();
  m.nodes.push_back({50, 50, 50});
  EXPECT_NO_THROW(check_tet_mesh(m, "test"));
  EXPECT_EQ(bounding_box(m).max, Vec3(1, 1, 1));
  const auto shortest = shortest_incident_edge(m);
  ASSERT_EQ(shortest.size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(shortest[i], 1.0);
  EXPECT_EQ(shortest[4], std::numeric_limits<double>::infinity());
}

TEST(MeshTopology, EmptyMesh) {
  const TetMesh m;
  EXPECT_EQ(total_volume(m), 0);
  EXPECT_EQ(mean_edge_length(m), 0);
  EXPECT_TRUE(boundary_faces(m).empty());
  EXPECT_EQ(bounding_box(m).max, Vec3());
}

TEST(MeshCheck, RefusesAMeshWithoutTets) {
  TetMesh m;
  m.nodes = {{0, 0, 0}};
  const std::string e = input_error([&] { check_tet_mesh(m, "specimen.file 'a.msh'"); });
  EXPECT_CONTAINS(e, "specimen.file 'a.msh'");
  EXPECT_CONTAINS(e, "no tetrahedra");
}

TEST(MeshCheck, RefusesAnIndexOutOfRange) {
  TetMesh m = one_tet();
  m.tets[0][3] = 4;
  const std::string e = input_error([&] { check_tet_mesh(m, "src"); });
  EXPECT_CONTAINS(e, "src: tetrahedron 0");
  EXPECT_CONTAINS(e, "refers to node 4 but the mesh has 4 nodes");
}

TEST(MeshCheck, RefusesANonFiniteNode) {
  TetMesh m = one_tet();
  m.nodes[2].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_CONTAINS(input_error([&] { check_tet_mesh(m, "src"); }), "node 2 has a non-finite coordinate");
}

TEST(MeshCheck, RefusesAnInvertedTet) {
  TetMesh m = kuhn_cube();
  std::swap(m.tets[3][0], m.tets[3][1]);
  const std::string e = input_error([&] { check_tet_mesh(m, "src"); });
  EXPECT_CONTAINS(e, "src: 1 of 6 tetrahedra are inverted or flat");
  EXPECT_CONTAINS(e, "tetrahedron 3");
}

TEST(MeshCheck, RefusesAFlatTet) {
  TetMesh m = kuhn_cube();
  m.nodes.push_back({0.5, 0.5, 0});  // on the bottom face, with three of its corners
  m.tets.push_back({0, 1, 2, 8});
  EXPECT_CONTAINS(input_error([&] { check_tet_mesh(m, "src"); }), "inverted or flat");
  // Nearly flat: 2e-13 of the mean volume (the limit is 1e-12).
  TetMesh n = one_tet();
  n.nodes.push_back({0, 0, -1e-13});
  n.tets.push_back({0, 2, 1, 4});
  ASSERT_GT(tet_volume(n, 1), 0);
  EXPECT_CONTAINS(input_error([&] { check_tet_mesh(n, "src"); }), "tetrahedron 1");
}

TEST(MeshCheck, RefusesAFaceSharedByThreeTets) {
  TetMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}, {0.2, 0.2, 2}};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}, {0, 1, 2, 5}};
  const std::string e = input_error([&] { check_tet_mesh(m, "src"); });
  EXPECT_CONTAINS(e, "the face with nodes 0 1 2 is shared by 3 tetrahedra");
}

TEST(MeshCheck, RefusesTwoTetsOnTheSameSideOfAFace) {
  TetMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 2}};
  m.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}};
  EXPECT_CONTAINS(input_error([&] { check_tet_mesh(m, "src"); }), "tetrahedra 0 and 1 share the face");
}

TEST(MeshCheck, AcceptsTwoTetsOnOppositeSidesOfAFace) {
  TetMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  EXPECT_NO_THROW(check_tet_mesh(m, "src"));
  EXPECT_EQ(boundary_faces(m).size(), 6u);
}

// Two tets that touch along one edge only: the boundary is not a closed manifold surface
// (four boundary faces meet at that edge).
TEST(MeshCheck, RefusesABoundaryThatIsNotClosed) {
  TetMesh m;
  m.nodes = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0.5}, {-1, 0, 0.3}, {0, -1, 0.6}};
  m.tets = {{0, 1, 2, 3}, {0, 1, 4, 5}};
  orient(m);
  const std::string e = input_error([&] { check_tet_mesh(m, "specimen.file 'x.msh'"); });
  EXPECT_CONTAINS(e, "specimen.file 'x.msh': the boundary is not a closed surface");
  EXPECT_CONTAINS(e, "between nodes 0 and 1 is shared by 4 boundary faces");
}

}  // namespace
}  // namespace cdem
