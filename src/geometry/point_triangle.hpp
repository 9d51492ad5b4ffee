// Distance from a point to a triangle (the closest-point regions of Ericson, Real-Time Collision
// Detection, 2005, section 5.1.5), with the part of the triangle (vertex, edge or inside) that
// holds the closest point: the signed distance takes its pseudo-normal (geometry/surface_mesh.hpp).
#pragma once
#include <cstdint>

#include "core/vec3.hpp"

namespace cdem {

// The Voronoi region of the triangle (a, b, c) that a point falls in.
enum class TriangleFeature : std::uint8_t { vertex_a, vertex_b, vertex_c, edge_ab, edge_ac, edge_bc, inside };

struct TrianglePoint {
  Vec3 point;
  TriangleFeature feature;
};

inline TrianglePoint closest_feature_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  using F = TriangleFeature;
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {a, F::vertex_a};
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {b, F::vertex_b};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + (d1 / (d1 - d3)) * ab, F::edge_ab};
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {c, F::vertex_c};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + (d2 / (d2 - d6)) * ac, F::edge_ac};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), F::edge_bc};
  const double denom = 1.0 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), F::inside};
}

inline Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return closest_feature_on_triangle(p, a, b, c).point;
}

inline double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return norm(p - closest_point_on_triangle(p, a, b, c));
}

}  // namespace cdem
