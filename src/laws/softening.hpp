// The softening zeta of one cohesive link (docs/model.md 1.4). The paper gives every link the same
// zeta, so a link dissipates, per unit of its area, g = T^2 (1 + zeta) D_init / (2 E_n) (the triangle
// of Fig. 5 over Sint, Kn = E_n Sint / D_init): proportional to its length, so the fracture energy of
// a specimen falls with its DE size. The regularised law (an extension, the crack band of Bazant &
// Oh 1983, Materials and Structures 16:155) keeps (1 + zeta_link) D_init = (1 + zeta) l_ref, the
// same g for every link: the energy per crack area no longer depends on the DE size.
#pragma once
#include <algorithm>

#include "laws/interaction.hpp"

namespace cdem {

// T: double, or the lanes of core/lanes.hpp. A link longer than (1 + zeta) l_ref cannot keep the
// energy with a softening branch: it breaks at its peak (zeta_link = 0), the most brittle law.
template <class T>
inline T link_softening(const T& initial_distance, const LawSettings& s) {
  if (!(s.softening_length > 0)) return T(s.softening);
  using std::max;
  return max(T(s.softening_length) / initial_distance - 1.0, T(0.0));
}

}  // namespace cdem
