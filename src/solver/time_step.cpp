#include "solver/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cdem {

namespace {

// One of the two sums of the step's formula per particle and axis over the interactions of the lists:
// K^t (rotational false) or K^r (true). Each sum has one order, the lists', whatever the pass.
void stiffness_sums(std::vector<Vec3>& k, bool rotational, const Particles& p, const InteractionList* const* lists,
                    int n_lists, const InteractionModel& model) {
  std::fill(k.begin(), k.end(), Vec3{});
  for (int l = 0; l < n_lists; ++l) {
    const InteractionList& list = *lists[l];
    for (std::size_t q = 0; q < list.size(); ++q) {
      const std::uint32_t ia = list.a[q], ib = list.b[q];
      const Vec3 branch = p.position[ib] - p.position[ia];
      const double d = norm(branch);
      // A candidate that touches becomes a contact at its next evaluation: count it already.
      if (list.state(q) == 0 && d > p.radius[ia] + p.radius[ib]) continue;
      const Vec3 nrm = branch / d;
      const double half_gap = 0.5 * (d - p.radius[ia] - p.radius[ib]);
      const PairStiffness c = model.stiffness(list, q, p.radius);
      const double ra = p.radius[ia] + half_gap, rb = p.radius[ib] + half_gap;
      for (int ax = 0; ax < 3; ++ax) {
        const double n2 = nrm[ax] * nrm[ax];
        if (rotational) {
          k[ia][ax] += (c.shear * ra * ra + c.rolling) * (1 - n2);
          k[ib][ax] += (c.shear * rb * rb + c.rolling) * (1 - n2);
        } else {
          const double kt = (c.normal - c.shear) * n2 + c.shear;
          k[ia][ax] += kt;
          k[ib][ax] += kt;
        }
      }
    }
  }
}

}  // namespace

// Two passes over the interactions, one per sum, so that one Vec3 a particle is held, not two
// (24 bytes a DE at the solver's peak of memory, docs/performance.md).
double critical_time_step(const Particles& p, const InteractionList* const* lists, int n_lists,
                          const InteractionModel& model, const std::vector<std::uint32_t>* subset) {
  const std::size_t n = p.size();
  const std::size_t m = subset ? subset->size() : n;
  std::vector<Vec3> k(n);
  double ratio = std::numeric_limits<double>::infinity();  // min of m/K and I/K
  const MassRule rule = p.mass_rule();
  for (bool rotational : {false, true}) {
    stiffness_sums(k, rotational, p, lists, n_lists, model);
    for (std::size_t q = 0; q < m; ++q) {
      const std::size_t i = subset ? (*subset)[q] : q;
      const double inertia = rotational ? rule.inertia(p.radius[i]) : rule.mass(p.radius[i]);
      for (int ax = 0; ax < 3; ++ax)
        if (k[i][ax] > 0) ratio = std::min(ratio, inertia / k[i][ax]);
    }
  }
  return std::sqrt(2.0) * std::sqrt(ratio);
}

}  // namespace cdem
