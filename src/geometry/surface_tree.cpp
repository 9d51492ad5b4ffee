#include "geometry/surface_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "geometry/point_triangle.hpp"

namespace cdem {
namespace {

constexpr std::uint32_t kLeafSize = 4;

double box_distance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  double d2 = 0;
  for (int d = 0; d < 3; ++d) {
    const double v = std::max({lo[d] - p[d], 0.0, p[d] - hi[d]});
    d2 += v * v;
  }
  return d2;
}

}  // namespace

SurfaceTree::SurfaceTree(const SurfaceMesh& surface, const std::string& source) {
  const std::vector<PseudoNormals> pseudo = pseudo_normals(surface, source);
  const std::size_t n = surface.triangles.size();
  if (n == 0) return;
  std::vector<Vec3> centroid(n);
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const auto& v = surface.triangles[t];
    centroid[t] = (surface.nodes[v[0]] + surface.nodes[v[1]] + surface.nodes[v[2]]) / 3.0;
    order[t] = t;
  }
  nodes_.reserve(2 * (n / kLeafSize + 1));
  nodes_.emplace_back();
  build(0, order, 0, static_cast<std::uint32_t>(n), centroid);
  items_.reserve(n);
  for (std::uint32_t t : order) {
    const auto& v = surface.triangles[t];
    const Vec3 &a = surface.nodes[v[0]], &b = surface.nodes[v[1]], &c = surface.nodes[v[2]];
    const Vec3 normal = cross(b - a, c - a);
    items_.push_back({a, b, c, normal / norm(normal), pseudo[t], t});
  }
  bound(0);
}

// Splits at the median of the centroids along the longest side of their box (ties by index: the
// same tree for the same surface whatever std::nth_element does).
void SurfaceTree::build(std::uint32_t slot, std::vector<std::uint32_t>& order, std::uint32_t first,
                        std::uint32_t count, const std::vector<Vec3>& centroid) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 clo{inf, inf, inf}, chi{-inf, -inf, -inf};
  for (std::uint32_t i = first; i < first + count; ++i)
    for (int d = 0; d < 3; ++d) {
      clo[d] = std::min(clo[d], centroid[order[i]][d]);
      chi[d] = std::max(chi[d], centroid[order[i]][d]);
    }
  nodes_[slot].first = first;
  nodes_[slot].count = count;
  if (count <= kLeafSize) return;
  const Vec3 span = chi - clo;
  const int axis = span.x >= span.y && span.x >= span.z ? 0 : (span.y >= span.z ? 1 : 2);
  const std::uint32_t half = count / 2;
  std::nth_element(order.begin() + first, order.begin() + first + half, order.begin() + first + count,
                   [&](std::uint32_t a, std::uint32_t b) {
                     return centroid[a][axis] != centroid[b][axis] ? centroid[a][axis] < centroid[b][axis] : a < b;
                   });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_[slot].count = 0;
  nodes_[slot].left = left;
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(left, order, first, half, centroid);
  build(left + 1, order, first + half, count - half, centroid);
}

void SurfaceTree::bound(std::uint32_t slot) {
  Node& node = nodes_[slot];
  constexpr double inf = std::numeric_limits<double>::infinity();
  node.lo = {inf, inf, inf};
  node.hi = {-inf, -inf, -inf};
  const auto grow = [&](const Vec3& lo, const Vec3& hi) {
    for (int d = 0; d < 3; ++d) {
      node.lo[d] = std::min(node.lo[d], lo[d]);
      node.hi[d] = std::max(node.hi[d], hi[d]);
    }
  };
  if (node.count > 0) {
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
      for (const Vec3& v : {items_[i].a, items_[i].b, items_[i].c}) grow(v, v);
    return;
  }
  bound(node.left);
  bound(node.left + 1);
  grow(nodes_[node.left].lo, nodes_[node.left].hi);
  grow(nodes_[node.left + 1].lo, nodes_[node.left + 1].hi);
}

std::optional<SurfaceTree::Nearest> SurfaceTree::nearest(const Vec3& p, double reach) const {
  if (nodes_.empty()) return std::nullopt;
  double best2 = reach * reach;
  std::uint32_t best = 0;
  TrianglePoint best_point{};
  bool found = false;
  std::uint32_t stack[64];
  int top = 0;
  if (box_distance2(p, nodes_[0].lo, nodes_[0].hi) <= best2) stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (box_distance2(p, node.lo, node.hi) > best2) continue;  // the best improved since it was pushed
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const Item& t = items_[i];
        const TrianglePoint q = closest_feature_on_triangle(p, t.a, t.b, t.c);
        const double d2 = norm2(p - q.point);
        const bool better = !found ? d2 <= best2 : (d2 < best2 || (d2 == best2 && t.triangle < items_[best].triangle));
        if (better) {
          best2 = d2;
          best = i;
          best_point = q;
          found = true;
        }
      }
      continue;
    }
    // The nearer child is visited first (pushed last).
    const std::uint32_t a = node.left, b = node.left + 1;
    const double da = box_distance2(p, nodes_[a].lo, nodes_[a].hi), db = box_distance2(p, nodes_[b].lo, nodes_[b].hi);
    const auto [near, far] = da <= db ? std::pair{a, b} : std::pair{b, a};
    if (std::max(da, db) <= best2) stack[top++] = far;
    if (std::min(da, db) <= best2) stack[top++] = near;
  }
  if (!found) return std::nullopt;
  const Item& t = items_[best];
  const Vec3 normal = pseudo_normal(t.pseudo, t.normal, best_point.feature);
  const double d = std::sqrt(best2);
  const bool outside = dot(p - best_point.point, normal) > 0;  // Baerentzen & Aanaes 2005, theorem 1
  return Nearest{outside ? d : -d, best_point.point, normal, t.triangle};
}

bool SurfaceTree::inside(const Vec3& p) const {
  const auto n = nearest(p, std::numeric_limits<double>::infinity());
  return n && n->distance <= 0;
}

}  // namespace cdem
