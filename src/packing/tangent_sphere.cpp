#include "packing/tangent_sphere.hpp"

#include <cmath>
#include <utility>

namespace cdem::packing {

bool solve3(double a[3][3], double b0[3], double b1[3]) {
  for (int i = 0; i < 3; ++i) {  // equilibrate: every row of unit size
    const double s = std::sqrt(a[i][0] * a[i][0] + a[i][1] * a[i][1] + a[i][2] * a[i][2]);
    if (!(s > 0)) return false;
    const double inv = 1.0 / s;
    for (int j = 0; j < 3; ++j) a[i][j] *= inv;
    b0[i] *= inv;
    b1[i] *= inv;
  }
  for (int col = 0; col < 3; ++col) {
    int piv = col;
    for (int i = col + 1; i < 3; ++i)
      if (std::abs(a[i][col]) > std::abs(a[piv][col])) piv = i;
    if (!(std::abs(a[piv][col]) > 1e-12)) return false;
    if (piv != col) {
      for (int j = 0; j < 3; ++j) std::swap(a[piv][j], a[col][j]);
      std::swap(b0[piv], b0[col]);
      std::swap(b1[piv], b1[col]);
    }
    for (int i = col + 1; i < 3; ++i) {
      const double f = a[i][col] / a[col][col];
      for (int j = col; j < 3; ++j) a[i][j] -= f * a[col][j];
      b0[i] -= f * b0[col];
      b1[i] -= f * b1[col];
    }
  }
  for (int i = 2; i >= 0; --i) {
    for (int j = i + 1; j < 3; ++j) {
      b0[i] -= a[i][j] * b0[j];
      b1[i] -= a[i][j] * b1[j];
    }
    b0[i] /= a[i][i];
    b1[i] /= a[i][i];
  }
  return true;
}

TangentSolutions tangent_spheres(const std::array<Ball, 4>& s) {
  TangentSolutions out;
  int k = 0;  // the smallest sphere is the reference: its offsets are the best conditioned
  for (int i = 1; i < 4; ++i)
    if (s[i].r < s[k].r) k = i;
  const Vec3 ck = s[k].c;
  const double rk = s[k].r;
  double a[3][3], u[3], v[3];
  int row = 0;
  for (int i = 0; i < 4; ++i) {
    if (i == k) continue;
    const Vec3 d = s[i].c - ck;
    a[row][0] = 2 * d.x;
    a[row][1] = 2 * d.y;
    a[row][2] = 2 * d.z;
    u[row] = norm2(d) - (s[i].r - rk) * (s[i].r + rk);
    v[row] = -2 * (s[i].r - rk);
    ++row;
  }
  if (!solve3(a, u, v)) return out;
  const Vec3 U{u[0], u[1], u[2]}, V{v[0], v[1], v[2]};
  const double qa = norm2(V) - 1, qb = 2 * (dot(U, V) - rk), qc = norm2(U) - rk * rk;
  double roots[2];
  int n = 0;
  const double scale = std::abs(qb) + std::abs(qc) / (rk > 0 ? rk : 1);
  if (std::abs(qa) * rk <= 1e-14 * scale) {  // degenerate: linear in r
    if (qb != 0) roots[n++] = -qc / qb;
  } else {
    double disc = qb * qb - 4 * qa * qc;
    if (disc < 0) {
      if (disc < -1e-12 * qb * qb) return out;
      disc = 0;
    }
    const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
    roots[n++] = q / qa;
    if (q != 0) roots[n++] = qc / q;
  }
  if (n == 2 && roots[1] < roots[0]) std::swap(roots[0], roots[1]);
  for (int i = 0; i < n; ++i) {
    const double r = roots[i];
    if (!(r > 0) || !std::isfinite(r)) continue;
    if (out.count == 1 && r == out.ball[0].r) continue;
    out.ball[out.count++] = Ball{ck + U + V * r, r};
  }
  return out;
}

}  // namespace cdem::packing
