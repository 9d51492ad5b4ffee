#include "packing/domain.hpp"

#include <algorithm>
#include <cmath>

namespace cdem::packing {

// Closest point on a triangle by Voronoi regions of its vertices, edges and face.
Vec3 closest_point(const Triangle& t, const Vec3& p) {
  const Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return t.a;
  const Vec3 bp = p - t.b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return t.b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return t.a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - t.c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return t.c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return t.a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return t.b + (t.c - t.b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return t.a + ab * (vb * denom) + ac * (vc * denom);
}

namespace {

// Compressed lists: for each cell, the items whose bounding box (inflated by pad) meets it.
template <class BoxOf>
void build_cells(const CellGrid& grid, std::size_t n_items, BoxOf box_of, std::vector<std::uint32_t>& start,
                 std::vector<std::uint32_t>& items) {
  start.assign(grid.cell_count() + 1, 0);
  for (std::size_t i = 0; i < n_items; ++i) {
    const auto [lo, hi] = box_of(i);
    grid.for_each_cell(lo, hi, [&](std::size_t c) { ++start[c + 1]; });
  }
  for (std::size_t c = 0; c < grid.cell_count(); ++c) start[c + 1] += start[c];
  items.assign(start.back(), 0);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n_items; ++i) {
    const auto [lo, hi] = box_of(i);
    grid.for_each_cell(lo, hi, [&](std::size_t c) { items[fill[c]++] = static_cast<std::uint32_t>(i); });
  }
}

std::pair<Vec3, Vec3> bbox(std::initializer_list<Vec3> pts, double pad) {
  Vec3 lo = *pts.begin(), hi = lo;
  for (const Vec3& p : pts)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  const Vec3 e{pad, pad, pad};
  return {lo - e, hi + e};
}

}  // namespace

Domain::Domain(const TetMesh& mesh, const MeshInfo& info, double virtual_radius, double face_cell)
    : mesh_(mesh), virtual_radius_(virtual_radius), length_scale_(info.mean_edge) {
  faces_.reserve(info.boundary.size());
  for (const BoundaryFace& f : info.boundary) {
    Triangle t{mesh.nodes[f.nodes[0]], mesh.nodes[f.nodes[1]], mesh.nodes[f.nodes[2]], {}, {}};
    const Vec3 n = cross(t.b - t.a, t.c - t.a);
    t.normal = n / norm(n);
    t.centroid = (t.a + t.b + t.c) / 3.0;
    faces_.push_back(t);
  }
  const double h = info.mean_edge;
  const Vec3 pad{h, h, h};
  tet_cells_ = CellGrid(info.lo - pad, info.hi + pad, h);
  face_cells_ = CellGrid(info.lo - pad, info.hi + pad, face_cell);
  const double eps = 1e-9 * h;
  for (const Triangle& t : faces_) face_box_.push_back(bbox({t.a, t.b, t.c}, eps));
  stamp_.assign(faces_.size(), 0);
  build_cells(
      tet_cells_, mesh.tets.size(),
      [&](std::size_t t) {
        const auto& v = mesh.tets[t];
        return bbox({mesh.nodes[v[0]], mesh.nodes[v[1]], mesh.nodes[v[2]], mesh.nodes[v[3]]}, eps);
      },
      tet_start_, tet_items_);
  build_cells(
      face_cells_, faces_.size(), [&](std::size_t f) { return face_box_[f]; },
      face_start_, face_items_);
  build_clearance();
}

void Domain::build_clearance() {
  const double h = face_cells_.cell_size();
  const double half_diagonal = 0.5 * std::sqrt(3.0) * h;
  clearance_.assign(face_cells_.cell_count(), 0);
  side_.assign(face_cells_.cell_count(), 0);
  std::vector<std::uint32_t> near;
  for (int k = 0; k < face_cells_.cells(2); ++k)
    for (int j = 0; j < face_cells_.cells(1); ++j)
      for (int i = 0; i < face_cells_.cells(0); ++i) {
        const Vec3 c = face_cells_.cell_centre(i, j, k);
        // A face not listed is farther than `look` from c (its box misses the cube of half-side look).
        const double look = 2.5 * h;
        faces_near(c, look, near);
        double d = look;
        for (std::uint32_t f : near) d = std::min(d, norm(c - closest_point(faces_[f], c)));
        const std::size_t idx = face_cells_.index(i, j, k);
        clearance_[idx] = std::max(0.0, d - half_diagonal);
        if (clearance_[idx] > 0) side_[idx] = contains_by_tets(c) ? 1 : -1;
      }
}

bool Domain::contains(const Vec3& p) const {
  if (face_cells_.covers(p)) {
    const signed char s = side_[face_cells_.index_of(p)];
    if (s != 0) return s > 0;
  }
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

void Domain::faces_near(const Vec3& p, double reach, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (++stamp_now_ == 0) {  // wrapped: reset the marks
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_now_ = 1;
  }
  const Vec3 e{reach, reach, reach};
  const Vec3 lo = p - e, hi = p + e;
  face_cells_.for_each_cell(lo, hi, [&](std::size_t c) {
    for (std::uint32_t k = face_start_[c]; k < face_start_[c + 1]; ++k) {
      const std::uint32_t f = face_items_[k];
      if (stamp_[f] == stamp_now_) continue;
      stamp_[f] = stamp_now_;
      const auto& [blo, bhi] = face_box_[f];
      if (blo.x > hi.x || blo.y > hi.y || blo.z > hi.z || bhi.x < lo.x || bhi.y < lo.y || bhi.z < lo.z) continue;
      out.push_back(f);
    }
  });
  std::sort(out.begin(), out.end());  // the order of the cells must not matter
}

std::optional<Domain::Nearest> Domain::nearest_boundary(const Vec3& p, double reach) const {
  if (face_cells_.covers(p) && clearance_[face_cells_.index_of(p)] > reach) return std::nullopt;
  faces_near(p, reach, scratch_);
  std::optional<Nearest> best;
  for (std::uint32_t f : scratch_) {
    const Vec3 q = closest_point(faces_[f], p);
    const double d = norm(p - q);
    if (d <= reach && (!best || d < best->distance)) best = Nearest{d, q, f};
  }
  return best;
}

bool Domain::fit_inside(Ball& b, double tol) const {
  if (!contains(b.c)) return false;
  for (int iter = 0; iter < 32; ++iter) {
    const auto n = nearest_boundary(b.c, b.r);
    if (!n || n->distance >= b.r - tol) return true;
    const double excess = b.r - n->distance;
    const Vec3 inward = n->distance > 1e-12 * length_scale_ ? (b.c - n->point) / n->distance : -faces_[n->face].normal;
    b.c += inward * (0.5 * excess);
    b.r -= 0.5 * excess;
  }
  const auto n = nearest_boundary(b.c, b.r);
  return !n || n->distance >= b.r - tol;
}

void Domain::virtual_near(const Vec3& p, double reach, std::vector<VirtualNeighbour>& out) const {
  out.clear();
  if (face_cells_.covers(p) && clearance_[face_cells_.index_of(p)] > reach) return;
  faces_near(p, reach, near_);
  const double same_plane = 1e-9 * length_scale_;
  for (std::uint32_t f : near_) {
    const Triangle& t = faces_[f];
    if (norm(p - closest_point(t, p)) > reach) continue;
    const Ball ball{t.centroid + t.normal * virtual_radius_, virtual_radius_};
    const double g = norm(p - ball.c) - ball.r;
    bool merged = false;
    for (VirtualNeighbour& v : out) {
      const Triangle& s = faces_[v.face];
      if (dot(s.normal, t.normal) > 1 - 1e-9 && std::abs(dot(s.normal, t.centroid - s.centroid)) < same_plane) {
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
