// Critical time step of the explicit scheme from translational AND rotational stiffness
// (docs/model.md 1.8, as YADE's GlobalStiffnessTimeStepper).
#pragma once
#include <cstdint>
#include <vector>

#include "solver/interaction_list.hpp"
#include "solver/interaction_model.hpp"
#include "solver/particles.hpp"

namespace cdem {

// sqrt(2) min_i sqrt(min(m_i / K^t_i, I_i / K^r_i)) over the three axes, with
// K^t_k = sum[(Kn - Ks) n_k^2 + Ks] and K^r_k = sum[(Ks r_c^2 + Kr)(1 - n_k^2)] over the active
// interactions of i (r_c: i's branch to the contact point), touching contact candidates included.
// The stiffnesses are the model's (InteractionModel::stiffness: the paper's Kr only with the MTL on).
// Returns +infinity when no particle is loaded. `subset`: the particles whose interactions are all
// in the lists (a rank's own), all when null.
double critical_time_step(const Particles& particles, const InteractionList* const* lists, int n_lists,
                          const InteractionModel& model, const std::vector<std::uint32_t>* subset = nullptr);

}  // namespace cdem
