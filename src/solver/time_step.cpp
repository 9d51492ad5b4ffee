#include "solver/time_step.hpp"

#include <cmath>
#include <limits>

namespace cdem {

double critical_time_step(const Particles& p, const InteractionList* const* lists, int n_lists,
                          const InteractionModel& model, const std::vector<std::uint32_t>* subset) {
  const std::size_t n = p.size();
  std::vector<Vec3> k_trans(n), k_rot(n);
  for (int l = 0; l < n_lists; ++l) {
    const InteractionList& list = *lists[l];
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::uint32_t ia = list.a[k], ib = list.b[k];
      const Vec3 branch = p.position[ib] - p.position[ia];
      const double d = norm(branch);
      // A candidate that touches becomes a contact at its next evaluation: count it already.
      if (list.state(k) == 0 && d > p.radius[ia] + p.radius[ib]) continue;
      const Vec3 nrm = branch / d;
      const double half_gap = 0.5 * (d - p.radius[ia] - p.radius[ib]);
      const PairStiffness c = model.stiffness(list, k, p.radius);
      const double kr = c.rolling;
      for (int ax = 0; ax < 3; ++ax) {
        const double n2 = nrm[ax] * nrm[ax];
        const double kt = (c.normal - c.shear) * n2 + c.shear;
        k_trans[ia][ax] += kt;
        k_trans[ib][ax] += kt;
        const double ra = p.radius[ia] + half_gap, rb = p.radius[ib] + half_gap;
        k_rot[ia][ax] += (c.shear * ra * ra + kr) * (1 - n2);
        k_rot[ib][ax] += (c.shear * rb * rb + kr) * (1 - n2);
      }
    }
  }
  double ratio = std::numeric_limits<double>::infinity();  // min of m/K and I/K
  const std::size_t m = subset ? subset->size() : n;
  for (std::size_t q = 0; q < m; ++q) {
    const std::size_t i = subset ? (*subset)[q] : q;
    for (int ax = 0; ax < 3; ++ax) {
      if (k_trans[i][ax] > 0) ratio = std::min(ratio, p.mass[i] / k_trans[i][ax]);
      if (k_rot[i][ax] > 0) ratio = std::min(ratio, p.inertia[i] / k_rot[i][ax]);
    }
  }
  return std::sqrt(2.0) * std::sqrt(ratio);
}

}  // namespace cdem
