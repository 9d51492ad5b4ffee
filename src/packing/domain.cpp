#include "packing/domain.hpp"

#include <algorithm>
#include <cmath>

namespace cdem::packing {

namespace {

std::vector<Triangle> boundary_triangles(const TetMesh& mesh, const MeshInfo& info) {
  std::vector<Triangle> faces;
  faces.reserve(info.boundary.size());
  for (const BoundaryFace& f : info.boundary)
    faces.push_back(make_triangle(mesh.nodes[f.nodes[0]], mesh.nodes[f.nodes[1]], mesh.nodes[f.nodes[2]]));
  return faces;
}

}  // namespace

Domain::Domain(const TetMesh& mesh, const MeshInfo& info, double virtual_radius, double face_cell,
               const SurfaceMesh& true_surface)
    : mesh_(mesh), virtual_radius_(virtual_radius), length_scale_(info.mean_edge) {
  const double h = info.mean_edge;
  const Vec3 pad{h, h, h};
  const double eps = 1e-9 * h;
  tet_cells_ = CellGrid(info.lo - pad, info.hi + pad, h);
  build_cells(
      tet_cells_, mesh.tets.size(),
      [&](std::size_t t) {
        const auto& v = mesh.tets[t];
        return padded_box({mesh.nodes[v[0]], mesh.nodes[v[1]], mesh.nodes[v[2]], mesh.nodes[v[3]]}, eps);
      },
      tet_start_, tet_items_);
  boundary_ = FaceIndex(boundary_triangles(mesh, info), info.lo - pad, info.hi + pad, face_cell, eps);
  boundary_.set_sides([this](const Vec3& c) { return contains_by_tets(c); });
  for (const Triangle& t : boundary_.faces()) anchor_.push_back(t.centroid);
  if (!true_surface.empty()) {
    true_.emplace(true_surface, "the true surface");
    Vec3 lo = info.lo, hi = info.hi;  // and the true surface's box: a convex one bulges past the nodes
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], true_->lo()[d]);
      hi[d] = std::max(hi[d], true_->hi()[d]);
    }
    true_sides_ = SideCells(*true_, lo - pad, hi + pad, face_cell);
    // Each virtual sphere moves along its face's normal to the plane through the point of the
    // true surface nearest the face's centroid: the chords of a round surface lie up to their
    // depth inside it (a convex one: a gap) or outside it (a hole: spheres to push back).
    const std::vector<Triangle>& faces = boundary_.faces();
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const Triangle& t = faces[f];
      const auto n = true_->nearest(t.centroid, INFINITY);
      if (n) anchor_[f] = t.centroid + t.normal * dot(n->point - t.centroid, t.normal);
    }
  }
}

bool Domain::contains(const Vec3& p) const {
  if (true_) return inside_true_surface(p);
  if (const signed char s = boundary_.side(p)) return s > 0;
  return contains_by_tets(p);
}

bool Domain::contains_by_tets(const Vec3& p) const {
  const std::size_t c = tet_cells_.index_of(p);
  for (std::uint32_t k = tet_start_[c]; k < tet_start_[c + 1]; ++k) {
    const auto& v = mesh_.tets[tet_items_[k]];
    const Vec3 &a = mesh_.nodes[v[0]], &b = mesh_.nodes[v[1]], &cc = mesh_.nodes[v[2]], &d = mesh_.nodes[v[3]];
    const double vol = tet_volume(a, b, cc, d);
    const double tol = -1e-10 * vol;
    if (tet_volume(p, b, cc, d) >= tol && tet_volume(a, p, cc, d) >= tol && tet_volume(a, b, p, d) >= tol &&
        tet_volume(a, b, cc, p) >= tol)
      return true;
  }
  return false;
}

bool Domain::inside_true_surface(const Vec3& p) const {
  if (const signed char s = true_sides_.side(p)) return s > 0;
  const auto n = true_->nearest(p, true_sides_.crossed_reach());
  return n ? n->distance <= 0 : true_->inside(p);
}

std::optional<Domain::Nearest> Domain::nearest_boundary(const Vec3& p, double reach) const {
  if (true_) {
    const auto n = true_->nearest(p, reach);
    if (!n) return std::nullopt;
    return Nearest{std::abs(n->distance), n->point, n->normal};
  }
  const auto n = boundary_.nearest(p, reach);
  if (!n) return std::nullopt;
  return Nearest{n->distance, n->point, n->normal};
}

bool Domain::fit_inside(Ball& b, double tol) const {
  if (true_) return fit_inside_true_surface(b, tol);
  if (!contains(b.c)) return false;
  for (int iter = 0; iter < 32; ++iter) {
    const auto n = nearest_boundary(b.c, b.r);
    if (!n || n->distance >= b.r - tol) return true;
    const double excess = b.r - n->distance;
    const Vec3 inward = n->distance > 1e-12 * length_scale_ ? (b.c - n->point) / n->distance : -n->normal;
    b.c += inward * (0.5 * excess);
    b.r -= 0.5 * excess;
  }
  const auto n = nearest_boundary(b.c, b.r);
  return !n || n->distance >= b.r - tol;
}

// With the signed distance s (negative inside) the sphere crosses by d = r + s, inside or not:
// moving the centre by d/2 towards the surface's inside and shrinking by d/2 leaves it touching,
// at s' = (s - r) / 2 < 0, for a plane; a curved surface or a corner takes a few rounds.
bool Domain::fit_inside_true_surface(Ball& b, double tol) const {
  for (int iter = 0; iter <= 32; ++iter) {
    const auto n = true_->nearest(b.c, b.r);
    if (!n) return inside_true_surface(b.c);  // nothing within a radius: wholly inside, or wholly outside
    const double excess = b.r + n->distance;
    if (excess <= tol) return true;
    if (iter == 32) break;
    // Inward: from the centre to the surface point when outside, away from it when inside.
    const Vec3 inward =
        std::abs(n->distance) > 1e-12 * length_scale_ ? (n->point - b.c) / n->distance : -n->normal;
    b.c += inward * (0.5 * excess);
    b.r -= 0.5 * excess;
  }
  return false;
}

void Domain::virtual_near(const Vec3& p, double reach, std::vector<VirtualNeighbour>& out) const {
  out.clear();
  if (boundary_.clear_of(p, reach)) return;
  boundary_.near(p, reach, near_);
  const double same_plane = 1e-9 * length_scale_;
  const std::vector<Triangle>& faces = boundary_.faces();
  for (std::uint32_t f : near_) {
    const Triangle& t = faces[f];
    if (norm(p - closest_point(t, p)) > reach) continue;
    const Ball ball{anchor_[f] + t.normal * virtual_radius_, virtual_radius_};
    const double g = norm(p - ball.c) - ball.r;
    bool merged = false;
    for (VirtualNeighbour& v : out) {
      const Triangle& s = faces[v.face];
      if (dot(s.normal, t.normal) > 1 - 1e-9 && std::abs(dot(s.normal, anchor_[f] - anchor_[v.face])) < same_plane) {
        if (g < v.gap) v = {f, ball, g};
        merged = true;
        break;
      }
    }
    if (!merged) out.push_back({f, ball, g});
  }
  std::sort(out.begin(), out.end(), [](const VirtualNeighbour& a, const VirtualNeighbour& b) {
    return a.gap != b.gap ? a.gap < b.gap : a.face < b.face;
  });
}

}  // namespace cdem::packing
