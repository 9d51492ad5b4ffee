// Geometry of the voids between spheres (docs/model.md 3, step 11), and the solid fraction inside a
// probe sphere. Pure functions.
#pragma once
#include <array>
#include <cmath>
#include <numbers>

#include "packing/ball.hpp"

namespace cdem::packing {

// The solid angle of the tet (a, b, c, d) at vertex a, in steradians (Van Oosterom & Strackee).
inline double solid_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 x = b - a, y = c - a, z = d - a;
  const double lx = norm(x), ly = norm(y), lz = norm(z);
  const double num = std::abs(dot(x, cross(y, z)));
  const double den = lx * ly * lz + dot(x, y) * lz + dot(x, z) * ly + dot(y, z) * lx;
  return 2 * std::atan2(num, den);
}

// The tet spanned by the four centres, less the sector of each sphere inside its solid angle
// (Omega r^3 / 3). Negative when the spheres overfill the tet.
inline double void_volume(const std::array<Ball, 4>& s) {
  const Vec3 &a = s[0].c, &b = s[1].c, &c = s[2].c, &d = s[3].c;
  double v = std::abs(dot(b - a, cross(c - a, d - a))) / 6.0;
  const double r3[4] = {s[0].r * s[0].r * s[0].r, s[1].r * s[1].r * s[1].r, s[2].r * s[2].r * s[2].r,
                        s[3].r * s[3].r * s[3].r};
  v -= solid_angle(a, b, c, d) * r3[0] / 3;
  v -= solid_angle(b, a, c, d) * r3[1] / 3;
  v -= solid_angle(c, a, b, d) * r3[2] / 3;
  v -= solid_angle(d, a, b, c) * r3[3] / 3;
  return v;
}

inline double ball_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// The volume of the intersection of two spheres.
inline double intersection_volume(const Ball& a, const Ball& b) {
  const double d = norm(a.c - b.c);
  if (d >= a.r + b.r) return 0;
  if (d <= std::abs(a.r - b.r)) return ball_volume(std::min(a.r, b.r));
  const double R = a.r, r = b.r, t = R + r - d;
  return std::numbers::pi * t * t * (d * d + 2 * d * r - 3 * r * r + 2 * d * R + 6 * r * R - 3 * R * R) / (12 * d);
}

}  // namespace cdem::packing
