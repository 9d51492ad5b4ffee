#include "geometry/mesh_topology.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"

namespace cdem {
namespace {

// The faces of a positively oriented tet (0,1,2,3), opposite nodes 0, 1, 2, 3, with the outward
// normal: a face taken as (i,j,k) with (j-i)x(k-i) pointing away from the fourth node.
constexpr std::array<std::array<int, 3>, 4> kOutwardFaces{{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};
constexpr std::array<std::array<int, 2>, 6> kEdges{{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t{a} << 32) | b;
}

// One face of one tet: its nodes sorted (the key), the tet, the local face, and whether the
// outward triple is an even permutation of the sorted one (two tets sharing a face from opposite
// sides see it with opposite parities).
struct FaceRecord {
  std::array<std::uint32_t, 3> key;
  std::uint32_t tet;
  std::uint8_t local;
  bool even;
};

FaceRecord face_record(const std::array<std::uint32_t, 4>& t, std::uint32_t tet, int local) {
  const auto& f = kOutwardFaces[static_cast<std::size_t>(local)];
  std::array<std::uint32_t, 3> k{t[static_cast<std::size_t>(f[0])], t[static_cast<std::size_t>(f[1])],
                                 t[static_cast<std::size_t>(f[2])]};
  bool even = true;  // bubble sort of three, counting swaps
  if (k[0] > k[1]) { std::swap(k[0], k[1]); even = !even; }
  if (k[1] > k[2]) { std::swap(k[1], k[2]); even = !even; }
  if (k[0] > k[1]) { std::swap(k[0], k[1]); even = !even; }
  return {k, tet, static_cast<std::uint8_t>(local), even};
}

// All 4T face records, sorted by key (then tet, local: deterministic).
std::vector<FaceRecord> sorted_faces(const TetMesh& mesh) {
  std::vector<FaceRecord> faces;
  faces.reserve(4 * mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) faces.push_back(face_record(mesh.tets[t], static_cast<std::uint32_t>(t), f));
  std::sort(faces.begin(), faces.end(), [](const FaceRecord& a, const FaceRecord& b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.tet != b.tet) return a.tet < b.tet;
    return a.local < b.local;
  });
  return faces;
}

BoundaryFace to_boundary_face(const TetMesh& mesh, const FaceRecord& r) {
  const auto& t = mesh.tets[r.tet];
  const auto& f = kOutwardFaces[r.local];
  return {{t[static_cast<std::size_t>(f[0])], t[static_cast<std::size_t>(f[1])], t[static_cast<std::size_t>(f[2])]},
          r.tet};
}

std::string nodes_text(const std::array<std::uint32_t, 4>& t) {
  return fmt::format("{} {} {} {}", t[0], t[1], t[2], t[3]);
}

}  // namespace

double tet_volume(const TetMesh& mesh, std::size_t tet) {
  const auto& t = mesh.tets[tet];
  return tet_signed_volume(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]], mesh.nodes[t[3]]);
}

double total_volume(const TetMesh& mesh) {
  double v = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) v += tet_volume(mesh, t);
  return v;
}

BoundingBox bounding_box(const TetMesh& mesh) {
  if (mesh.tets.empty()) return {};
  constexpr double inf = std::numeric_limits<double>::infinity();
  BoundingBox b{{inf, inf, inf}, {-inf, -inf, -inf}};
  for (const auto& t : mesh.tets)
    for (std::uint32_t n : t) {
      const Vec3& p = mesh.nodes[n];
      for (int i = 0; i < 3; ++i) {
        b.min[i] = std::min(b.min[i], p[i]);
        b.max[i] = std::max(b.max[i], p[i]);
      }
    }
  return b;
}

std::vector<BoundaryFace> boundary_faces(const TetMesh& mesh) {
  const std::vector<FaceRecord> faces = sorted_faces(mesh);
  std::vector<FaceRecord> owned_once;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i == 1) owned_once.push_back(faces[i]);
    i = j;
  }
  std::sort(owned_once.begin(), owned_once.end(), [](const FaceRecord& a, const FaceRecord& b) {
    return a.tet != b.tet ? a.tet < b.tet : a.local < b.local;
  });
  std::vector<BoundaryFace> out;
  out.reserve(owned_once.size());
  for (const FaceRecord& r : owned_once) out.push_back(to_boundary_face(mesh, r));
  return out;
}

std::vector<std::array<std::uint32_t, 2>> unique_edges(const TetMesh& mesh) {
  std::vector<std::uint64_t> keys;
  keys.reserve(6 * mesh.tets.size());
  for (const auto& t : mesh.tets)
    for (const auto& e : kEdges) keys.push_back(edge_key(t[static_cast<std::size_t>(e[0])], t[static_cast<std::size_t>(e[1])]));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<std::array<std::uint32_t, 2>> edges;
  edges.reserve(keys.size());
  for (std::uint64_t k : keys) edges.push_back({static_cast<std::uint32_t>(k >> 32), static_cast<std::uint32_t>(k)});
  return edges;
}

double mean_edge_length(const TetMesh& mesh) {
  const auto edges = unique_edges(mesh);
  if (edges.empty()) return 0;
  double sum = 0;
  for (const auto& e : edges) sum += norm(mesh.nodes[e[1]] - mesh.nodes[e[0]]);
  return sum / static_cast<double>(edges.size());
}

std::vector<double> shortest_incident_edge(const TetMesh& mesh) {
  std::vector<double> shortest(mesh.nodes.size(), std::numeric_limits<double>::infinity());
  for (const auto& e : unique_edges(mesh)) {
    const double l = norm(mesh.nodes[e[1]] - mesh.nodes[e[0]]);
    shortest[e[0]] = std::min(shortest[e[0]], l);
    shortest[e[1]] = std::min(shortest[e[1]], l);
  }
  return shortest;
}

void check_tet_mesh(const TetMesh& mesh, const std::string& source) {
  const std::size_t n_nodes = mesh.nodes.size(), n_tets = mesh.tets.size();
  if (n_tets == 0)
    throw InputError(fmt::format("{}: the mesh has no tetrahedra: give a volume mesh of linear tetrahedra "
                                 "(in Gmsh: Mesh 3, or 'gmsh -3 file.geo')",
                                 source));
  if (n_nodes > std::numeric_limits<std::uint32_t>::max())
    throw InputError(fmt::format("{}: the mesh has {} nodes, more than 2^32 - 1", source, n_nodes));

  for (std::size_t t = 0; t < n_tets; ++t)
    for (std::uint32_t n : mesh.tets[t])
      if (n >= n_nodes)
        throw InputError(fmt::format("{}: tetrahedron {} (nodes {}) refers to node {} but the mesh has {} nodes "
                                     "(indices 0 to {}): the element table does not match the node table",
                                     source, t, nodes_text(mesh.tets[t]), n, n_nodes, n_nodes - 1));
  for (std::size_t i = 0; i < n_nodes; ++i)
    if (!is_finite(mesh.nodes[i]))
      throw InputError(fmt::format("{}: node {} has a non-finite coordinate ({}, {}, {}): fix the node table",
                                   source, i, mesh.nodes[i].x, mesh.nodes[i].y, mesh.nodes[i].z));

  std::vector<double> volume(n_tets);
  double abs_sum = 0;
  for (std::size_t t = 0; t < n_tets; ++t) {
    volume[t] = tet_volume(mesh, t);
    abs_sum += std::fabs(volume[t]);
  }
  const double mean = abs_sum / static_cast<double>(n_tets);
  const double floor = 1e-12 * mean;
  std::size_t bad = 0, first = n_tets;
  for (std::size_t t = 0; t < n_tets; ++t)
    if (!(volume[t] > floor)) {
      if (bad++ == 0) first = t;
    }
  if (bad > 0)
    throw InputError(fmt::format(
        "{}: {} of {} tetrahedra are inverted or flat (zero or negative volume; the first, tetrahedron {} with "
        "nodes {}, has volume {:.6g} m^3 against a mean of {:.6g} m^3): remesh the volume (in Gmsh: "
        "Mesh.Optimize = 1) or, for a hand-made mesh, list each tetrahedron's nodes in positive order",
        source, bad, n_tets, first, nodes_text(mesh.tets[first]), volume[first], mean));

  const std::vector<FaceRecord> faces = sorted_faces(mesh);
  std::vector<std::uint64_t> boundary_edges;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    const auto& k = faces[i].key;
    if (j - i > 2)
      throw InputError(fmt::format("{}: the face with nodes {} {} {} is shared by {} tetrahedra (at most two may "
                                   "share a face; {} is one of them): the mesh has overlapping or duplicated "
                                   "elements; remesh the volume",
                                   source, k[0], k[1], k[2], j - i, faces[i].tet));
    if (j - i == 2 && faces[i].even == faces[i + 1].even)
      throw InputError(fmt::format("{}: tetrahedra {} and {} share the face with nodes {} {} {} and lie on the "
                                   "same side of it: the mesh has overlapping or folded elements; remesh the volume",
                                   source, faces[i].tet, faces[i + 1].tet, k[0], k[1], k[2]));
    if (j - i == 1) {
      boundary_edges.push_back(edge_key(k[0], k[1]));
      boundary_edges.push_back(edge_key(k[0], k[2]));
      boundary_edges.push_back(edge_key(k[1], k[2]));
    }
    i = j;
  }
  std::sort(boundary_edges.begin(), boundary_edges.end());
  for (std::size_t i = 0; i < boundary_edges.size();) {
    std::size_t j = i + 1;
    while (j < boundary_edges.size() && boundary_edges[j] == boundary_edges[i]) ++j;
    if (j - i != 2)
      throw InputError(fmt::format("{}: the boundary is not a closed surface: its edge between nodes {} and {} "
                                   "is shared by {} boundary faces (a closed surface has exactly two at every "
                                   "edge): the volume is open, non-manifold or touches itself along an edge; "
                                   "fix the geometry so that it is one closed solid and remesh it",
                                   source, boundary_edges[i] >> 32, boundary_edges[i] & 0xffffffffu, j - i));
    i = j;
  }
}

}  // namespace cdem
