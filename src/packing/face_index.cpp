#include "packing/face_index.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/point_triangle.hpp"

namespace cdem::packing {

Triangle make_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  Triangle t{a, b, c, {}, {}};
  const Vec3 n = cross(b - a, c - a);
  t.normal = n / norm(n);
  t.centroid = (a + b + c) / 3.0;
  return t;
}

Vec3 closest_point(const Triangle& t, const Vec3& p) { return closest_point_on_triangle(p, t.a, t.b, t.c); }

std::pair<Vec3, Vec3> padded_box(std::initializer_list<Vec3> points, double pad) {
  Vec3 lo = *points.begin(), hi = lo;
  for (const Vec3& p : points)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  const Vec3 e{pad, pad, pad};
  return {lo - e, hi + e};
}

FaceIndex::FaceIndex(std::vector<Triangle> faces, const Vec3& lo, const Vec3& hi, double cell, double pad)
    : faces_(std::move(faces)), cells_(lo, hi, cell) {
  for (const Triangle& t : faces_) box_.push_back(padded_box({t.a, t.b, t.c}, pad));
  stamp_.assign(faces_.size(), 0);
  build_cells(
      cells_, faces_.size(), [&](std::size_t f) { return box_[f]; }, start_, items_);
  build_clearance();
}

void FaceIndex::build_clearance() {
  const double h = cells_.cell_size();
  const double half_diagonal = 0.5 * std::sqrt(3.0) * h;
  clearance_.assign(cells_.cell_count(), 0);
  side_.assign(cells_.cell_count(), 0);
  std::vector<std::uint32_t> near_faces;
  for (int k = 0; k < cells_.cells(2); ++k)
    for (int j = 0; j < cells_.cells(1); ++j)
      for (int i = 0; i < cells_.cells(0); ++i) {
        const Vec3 c = cells_.cell_centre(i, j, k);
        // A face not listed is farther than `look` from c (its box misses the cube of half-side look).
        const double look = 2.5 * h;
        near(c, look, near_faces);
        double d = look;
        for (std::uint32_t f : near_faces) d = std::min(d, norm(c - closest_point(faces_[f], c)));
        clearance_[cells_.index(i, j, k)] = std::max(0.0, d - half_diagonal);
      }
}

void FaceIndex::set_sides(const std::function<bool(const Vec3&)>& inside) {
  for (int k = 0; k < cells_.cells(2); ++k)
    for (int j = 0; j < cells_.cells(1); ++j)
      for (int i = 0; i < cells_.cells(0); ++i) {
        const std::size_t idx = cells_.index(i, j, k);
        if (clearance_[idx] > 0) side_[idx] = inside(cells_.cell_centre(i, j, k)) ? 1 : -1;
      }
}

bool FaceIndex::clear_of(const Vec3& p, double reach) const {
  return cells_.covers(p) && clearance_[cells_.index_of(p)] > reach;
}

signed char FaceIndex::side(const Vec3& p) const { return cells_.covers(p) ? side_[cells_.index_of(p)] : 0; }

void FaceIndex::near(const Vec3& p, double reach, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (++stamp_now_ == 0) {  // wrapped: reset the marks
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_now_ = 1;
  }
  const Vec3 e{reach, reach, reach};
  const Vec3 lo = p - e, hi = p + e;
  cells_.for_each_cell(lo, hi, [&](std::size_t c) {
    for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
      const std::uint32_t f = items_[k];
      if (stamp_[f] == stamp_now_) continue;
      stamp_[f] = stamp_now_;
      const auto& [blo, bhi] = box_[f];
      if (blo.x > hi.x || blo.y > hi.y || blo.z > hi.z || bhi.x < lo.x || bhi.y < lo.y || bhi.z < lo.z) continue;
      out.push_back(f);
    }
  });
  std::sort(out.begin(), out.end());  // the order of the cells must not matter
}

std::optional<FaceIndex::Nearest> FaceIndex::nearest(const Vec3& p, double reach) const {
  if (clear_of(p, reach)) return std::nullopt;
  near(p, reach, scratch_);
  std::optional<Nearest> best;
  for (std::uint32_t f : scratch_) {
    const Vec3 q = closest_point(faces_[f], p);
    const double d = norm(p - q);
    if (d <= reach && (!best || d < best->distance)) best = Nearest{d, q, f, faces_[f].normal};
  }
  return best;
}

}  // namespace cdem::packing
