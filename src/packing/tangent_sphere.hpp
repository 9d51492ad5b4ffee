// The spheres externally tangent to four given spheres (docs/model.md 3, step 6).
//
// With p = c - c_k relative to a reference sphere k, |c - c_i| = r + r_i for all four spheres.
// Subtracting sphere k's squared equation from the others gives a 3x3 linear system in p whose
// right-hand side is affine in r:  2 (c_i - c_k) . p = |c_i - c_k|^2 - r_i^2 + r_k^2 - 2 r (r_i - r_k).
// Solving it (Gaussian elimination with partial pivoting, rows equilibrated) for the two
// right-hand sides gives p = u + r v; substituting into |p|^2 = (r + r_k)^2 gives the quadratic
// (v.v - 1) r^2 + 2 (u.v - r_k) r + (u.u - r_k^2) = 0, whose positive roots are the solutions.
#pragma once
#include <array>

#include "packing/ball.hpp"

namespace cdem::packing {

struct TangentSolutions {
  int count = 0;               // 0, 1 or 2
  std::array<Ball, 2> ball{};  // by increasing radius
};

TangentSolutions tangent_spheres(const std::array<Ball, 4>& s);

// Solves A x = b for two right-hand sides by Gaussian elimination with partial pivoting.
// Returns false if A is singular relative to the size of its (equilibrated) rows.
bool solve3(double a[3][3], double b0[3], double b1[3]);

}  // namespace cdem::packing
