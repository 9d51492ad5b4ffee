// The data of the paper's interaction model (laws/cohesive_mtl_model.hpp): the states of an
// interaction, its constants, the material settings and the history it keeps between steps.
#pragma once
#include <cstdint>

#include "core/vec3.hpp"
#include "laws/pair.hpp"

namespace cdem {

enum class InteractionState : std::uint8_t {
  none,     // no interaction (a contact pair that is apart)
  intact,   // cohesive link, never past the tensile peak
  damaged,  // cohesive link on the softening branch or its secant (Kn2 < Kn)
  broken,   // former cohesive link: compression and friction only (docs/model.md 1.5)
  contact,  // frictional contact between a never-linked pair (docs/model.md 1.6)
};

const char* to_string(InteractionState s);

// Constants of one interaction (Eqs. 2, 10-12), fixed by its radii, its reference distance and the
// material. The structs the laws compute with are templates on the number type T: double, or eight
// interactions at once (core/lanes.hpp) on the solver's hot path.
template <class T>
struct InteractionConstantsOf {
  T normal_stiffness = 0;   // Kn, N/m
  T shear_stiffness = 0;    // Ks, N/m
  T rolling_stiffness = 0;  // Kr, N.m/rad
  T plastic_moment = 0;     // Mplas, N.m
  T interaction_area = 0;   // Sint = pi min(Ra,Rb)^2, m^2
  T initial_distance = 0;   // D_init, m (the stress-free distance of a link; Ra+Rb for a contact)
};
using InteractionConstants = InteractionConstantsOf<double>;

// The material's factors of Eqs. 2, 10-12, so that an interaction's constants follow from its two
// radii and its reference distance alone: the solver keeps only that distance and recomputes the
// rest at each evaluation (40 bytes a link less, docs/performance.md; laws/stiffness.hpp).
struct StiffnessRule {
  double normal_modulus = 0;  // E (1 + alpha) / (beta (1 + nu) + gamma (1 - alpha nu)) of Eq. 2, Pa (E for Fig. 8's runs)
  double shear_ratio = 0;     // Ks/Kn: (1 - alpha nu)/(1 + nu), or kappa of Fig. 8's runs
  double rolling_factor = 0;  // beta_r E of Eq. 11, Pa
  double plastic_factor = 0;  // eta T of Eq. 12, Pa
};

// Settings shared by every interaction of one material.
struct LawSettings {
  double tension_cutoff = 0;        // T, Pa
  double cohesion = 0;              // C0, Pa
  double softening = 0;             // zeta
  // Fracture-energy regularisation: (1 + zeta) l_ref, m, when on (0: off, every link softens with zeta).
  double softening_length = 0;
  double tan_friction_cohesive = 0; // tan(Phi_i)
  double tan_friction_contact = 0;  // tan(Phi_c)
  bool mtl_enabled = true;
  bool carry_rolling_frame = true;  // RollingFrame::carried
  StiffnessRule stiffness;          // the constants of an interaction from its radii and distance
};

// What an interaction remembers between steps. Vectors are in the global frame.
struct InteractionHistory {
  Vec3 shear_force;            // Fs, the tangential force on b, N
  // theta_e = theta_r - theta_p, rad: the total rolling vector (Eq. 7) less its irreversible part (Eq. 9),
  // the one rolling state the moment needs (docs/model.md 1.7).
  Vec3 elastic_rolling_angle;
  double max_opening = 0;      // kappa, the largest D - D_init reached, m
  InteractionState state = InteractionState::none;
  FailureMode failure = FailureMode::none;
};

}  // namespace cdem
