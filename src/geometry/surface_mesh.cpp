#include "geometry/surface_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"
#include "geometry/mesh_topology.hpp"

namespace cdem {
namespace {

// The nodes of each local edge, in TriangleFeature's order: ab, ac, bc.
constexpr int kEdge[3][2] = {{0, 1}, {0, 2}, {1, 2}};

// Does the triangle, walked a -> b -> c -> a, run from p to q?
bool runs(const std::array<std::uint32_t, 3>& t, std::uint32_t p, std::uint32_t q) {
  return (t[0] == p && t[1] == q) || (t[1] == p && t[2] == q) || (t[2] == p && t[0] == q);
}

std::array<std::uint32_t, 3> flipped(const std::array<std::uint32_t, 3>& t) { return {t[0], t[2], t[1]}; }

Vec3 unit(const Vec3& v) {
  const double n = norm(v);
  return n > 0 ? v / n : v;
}

// The solid angle of the triangle (a, b, c) seen from p, signed by its orientation
// (Van Oosterom & Strackee 1983, IEEE Trans. Biomed. Eng. 30(2), eq. 8).
double solid_angle(const Vec3& p, const Vec3& a0, const Vec3& b0, const Vec3& c0) {
  const Vec3 a = a0 - p, b = b0 - p, c = c0 - p;
  const double la = norm(a), lb = norm(b), lc = norm(c);
  const double numerator = dot(a, cross(b, c));
  const double denominator = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  return 2 * std::atan2(numerator, denominator);
}

double winding_number_of(const SurfaceMesh& s, const std::vector<std::uint32_t>& triangles, const Vec3& p) {
  double sum = 0;
  for (std::uint32_t t : triangles) {
    const auto& v = s.triangles[t];
    sum += solid_angle(p, s.nodes[v[0]], s.nodes[v[1]], s.nodes[v[2]]);
  }
  return sum / (4 * std::numbers::pi);
}

double volume_of(const SurfaceMesh& s, const std::vector<std::uint32_t>& triangles) {
  if (triangles.empty()) return 0;
  const Vec3 o = s.nodes[s.triangles[triangles.front()][0]];  // an origin near the surface: less cancellation
  double sum = 0;
  for (std::uint32_t t : triangles) {
    const auto& v = s.triangles[t];
    sum += dot(s.nodes[v[0]] - o, cross(s.nodes[v[1]] - o, s.nodes[v[2]] - o));
  }
  return sum / 6;
}

[[noreturn]] void not_closed(const SurfaceMesh& s, const std::string& source, std::uint32_t a, std::uint32_t b,
                             std::size_t count) {
  const Vec3 m = (s.nodes[a] + s.nodes[b]) * 0.5;
  throw InputError(fmt::format("{}: the surface triangulation is not closed: the edge at ({:.6g}, {:.6g}, {:.6g}) m "
                               "belongs to {} triangle(s), where a closed surface has two on every edge (make the "
                               "volumes closed solids that meet only along whole faces)",
                               source, m.x, m.y, m.z, count));
}

}  // namespace

SurfaceMesh boundary_surface(const TetMesh& mesh) {
  SurfaceMesh s;
  s.nodes = mesh.nodes;
  for (const BoundaryFace& f : boundary_faces(mesh)) s.triangles.push_back(f.nodes);
  return s;
}

std::vector<std::array<std::uint32_t, 3>> edge_neighbours(const SurfaceMesh& s, const std::string& source) {
  struct Side {
    std::uint32_t lo, hi, triangle, edge;
    bool operator<(const Side& o) const {
      return std::tie(lo, hi, triangle, edge) < std::tie(o.lo, o.hi, o.triangle, o.edge);
    }
  };
  std::vector<Side> sides;
  sides.reserve(3 * s.triangles.size());
  for (std::uint32_t t = 0; t < s.triangles.size(); ++t) {
    const auto& v = s.triangles[t];
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
      throw InputError(fmt::format("{}: surface triangle {} has a repeated node", source, t));
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t p = v[kEdge[k][0]], q = v[kEdge[k][1]];
      sides.push_back({std::min(p, q), std::max(p, q), t, k});
    }
  }
  std::sort(sides.begin(), sides.end());
  std::vector<std::array<std::uint32_t, 3>> out(s.triangles.size());
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi) ++j;
    if (j - i != 2) not_closed(s, source, sides[i].lo, sides[i].hi, j - i);
    out[sides[i].triangle][sides[i].edge] = sides[i + 1].triangle;
    out[sides[i + 1].triangle][sides[i + 1].edge] = sides[i].triangle;
    i = j;
  }
  return out;
}

void orient_outward(SurfaceMesh& s, const std::string& source) {
  const auto neighbour = edge_neighbours(s, source);
  const std::size_t n = s.triangles.size();
  // Consistent within each piece: a triangle and its neighbour run their shared edge in opposite
  // directions. Found by a walk over the shared edges (in index order: deterministic).
  std::vector<char> flip(n, 0);
  std::vector<std::int64_t> piece(n, -1);
  std::vector<std::vector<std::uint32_t>> pieces;
  const auto as_walked = [&](std::uint32_t t) { return flip[t] ? flipped(s.triangles[t]) : s.triangles[t]; };
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (piece[seed] >= 0) continue;
    pieces.emplace_back();
    auto& members = pieces.back();
    piece[seed] = static_cast<std::int64_t>(pieces.size() - 1);
    members.push_back(seed);
    for (std::size_t next = 0; next < members.size(); ++next) {
      const std::uint32_t t = members[next];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t u = neighbour[t][k];
        const std::uint32_t p = s.triangles[t][kEdge[k][0]], q = s.triangles[t][kEdge[k][1]];
        const bool t_runs = runs(as_walked(t), p, q);
        if (piece[u] < 0) {
          piece[u] = piece[t];
          flip[u] = runs(s.triangles[u], p, q) == t_runs;
          members.push_back(u);
        } else if (runs(as_walked(u), p, q) == t_runs) {
          throw InputError(
              fmt::format("{}: the surface triangulation cannot be oriented (a one-sided surface)", source));
        }
      }
    }
  }
  for (std::uint32_t t = 0; t < n; ++t)
    if (flip[t]) s.triangles[t] = flipped(s.triangles[t]);
  // Outward: a piece nested inside an even number of others bounds the solid from outside
  // (positive volume), inside an odd number it bounds a cavity (negative volume).
  for (const auto& members : pieces) {
    const auto& v = s.triangles[members.front()];
    const Vec3 point = (s.nodes[v[0]] + s.nodes[v[1]] + s.nodes[v[2]]) / 3.0;
    int depth = 0;
    for (const auto& other : pieces)
      if (&other != &members && std::abs(winding_number_of(s, other, point)) > 0.5) ++depth;
    const bool outward = (volume_of(s, members) > 0) == (depth % 2 == 0);
    if (!outward)
      for (std::uint32_t t : members) s.triangles[t] = flipped(s.triangles[t]);
  }
}

double enclosed_volume(const SurfaceMesh& s) {
  std::vector<std::uint32_t> all(s.triangles.size());
  for (std::uint32_t t = 0; t < all.size(); ++t) all[t] = t;
  return volume_of(s, all);
}

double winding_number(const SurfaceMesh& s, const Vec3& p) {
  std::vector<std::uint32_t> all(s.triangles.size());
  for (std::uint32_t t = 0; t < all.size(); ++t) all[t] = t;
  return winding_number_of(s, all, p);
}

std::vector<PseudoNormals> pseudo_normals(const SurfaceMesh& s, const std::string& source) {
  const auto neighbour = edge_neighbours(s, source);
  std::vector<Vec3> face(s.triangles.size()), at_node(s.nodes.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& v = s.triangles[t];
    face[t] = unit(cross(s.nodes[v[1]] - s.nodes[v[0]], s.nodes[v[2]] - s.nodes[v[0]]));
    for (int i = 0; i < 3; ++i) {
      const Vec3 e1 = s.nodes[v[(i + 1) % 3]] - s.nodes[v[i]], e2 = s.nodes[v[(i + 2) % 3]] - s.nodes[v[i]];
      const double angle = std::atan2(norm(cross(e1, e2)), dot(e1, e2));  // the triangle's angle at node i
      at_node[v[i]] += face[t] * angle;
    }
  }
  std::vector<PseudoNormals> out(s.triangles.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    for (int i = 0; i < 3; ++i) {
      out[t].vertex[i] = unit(at_node[s.triangles[t][i]]);
      out[t].edge[i] = unit(face[t] + face[neighbour[t][i]]);
    }
  }
  return out;
}

}  // namespace cdem
