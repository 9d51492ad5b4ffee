// The paper's interaction model as a policy type (Omar & Daudeville 2026; docs/model.md 1.2-1.7):
// cohesive links that soften, break in tension or shear and then act as frictional contacts, new
// frictional contacts between never-linked spheres, and the Moment Transfer Law on both. The
// solver, the checkpoint and `cdem law` know a model only through the members below (the
// requirements are listed in laws/models.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "core/lanes.hpp"
#include "laws/cohesive_mtl_law.hpp"
#include "laws/cohesive_normal.hpp"
#include "laws/energy.hpp"
#include "laws/interaction.hpp"
#include "laws/lane_kinematics.hpp"
#include "laws/material.hpp"
#include "laws/model_fields.hpp"
#include "laws/stiffness.hpp"

namespace cdem {

struct CohesiveMtlModel {
  static constexpr std::string_view name = "cohesive_mtl";
  static constexpr bool bonded = true;  // pairs can start linked

  using Constants = InteractionConstants;
  using History = InteractionHistory;
  using Settings = LawSettings;
  // What the solver keeps of the constants: the reference distance. The others follow from it,
  // the radii and the material (Eqs. 2, 10-12), recomputed at each evaluation.
  struct Stored {
    double initial_distance = 0;  // D_init, m
  };

  template <class C, class F>
  static constexpr void stored_fields(C& c, F&& f) {
    f(c.initial_distance);  // row 0
  }
  template <class H, class F>
  static constexpr void history_fields(H& h, F&& f) {
    f(h.state);  // flag 0
    f(h.failure);
    f(h.shear_force);            // value rows 0-2
    f(h.elastic_rolling_angle);  // 3-5
    f(h.max_opening);            // 6
  }
  // The rows above, for the eight-at-once code.
  static constexpr std::size_t shear_force_row = 0, elastic_rolling_angle_row = 3, max_opening_row = 6,
                               failure_flag = 1;

  // Names of the states (InteractionState order), and how many values each flag may take.
  static constexpr std::array<std::string_view, 5> state_names = {"none", "intact", "damaged", "broken", "contact"};
  static constexpr std::array<std::uint8_t, 2> flag_values = {5, 3};

  static Settings settings(const Material& m) { return law_settings(m); }
  // A link is stress-free at its initial distance; a contact's reference distance is Ra + Rb.
  static Stored link_stored(double /*ra*/, double /*rb*/, double initial_distance) { return {initial_distance}; }
  static Stored contact_stored(double ra, double rb) { return {ra + rb}; }
  static Constants constants(const Stored& st, double ra, double rb, const Settings& s) {
    return interaction_constants<double>(ra, rb, st.initial_distance, s.stiffness);
  }
  // The same, from the material (`cdem law`, the tests).
  static Constants link_constants(double ra, double rb, double initial_distance, const Material& m) {
    return interaction_constants(ra, rb, initial_distance, m);
  }
  static Constants contact_constants(double ra, double rb, const Material& m) {
    return interaction_constants(ra, rb, ra + rb, m);
  }
  static History link_history() {
    History h;
    h.state = InteractionState::intact;
    return h;
  }

  static PairActions evaluate(const PairKinematics& k, const Constants& c, const Settings& s, History& h) {
    return evaluate_interaction(k, c, s, h);
  }
  // The intact and damaged links of a full block that hold in this step, eight at once; returns the
  // lanes left to evaluate (bit i: interaction i of the block), whose rows it has not touched.
  static unsigned evaluate_lanes(const BlockPairs& pairs, const BlockRows& rows, const Settings& s);

  static double elastic_energy(const Vec3& branch, const Constants& c, const Settings& s, const History& h) {
    return interaction_elastic_energy(branch, c, s, h);
  }
  static double dissipated_energy(const Constants& c, const Settings& s, const History& h) {
    return normal_dissipated_energy(c, s, h);
  }
  // 1 - Kn2/Kn for a link, 1 once broken, 0 for a contact.
  static double damage(const Constants& c, const Settings& s, const History& h) {
    switch (h.state) {
      case InteractionState::intact:
      case InteractionState::damaged:
        return cohesive_damage(h.max_opening, c.normal_stiffness, s.tension_cutoff * c.interaction_area,
                               link_softening(c.initial_distance, s));
      case InteractionState::broken: return 1.0;
      default: return 0.0;
    }
  }
  // The stiffnesses the critical time step sees (the MTL's only when it is on).
  static PairStiffness stiffness(const Constants& c, const Settings& s) {
    return {c.normal_stiffness, c.shear_stiffness, s.mtl_enabled ? c.rolling_stiffness : 0.0};
  }
  static std::uint8_t state(const History& h) { return static_cast<std::uint8_t>(h.state); }
  static bool is_contact(std::uint8_t state) { return state == static_cast<std::uint8_t>(InteractionState::contact); }
  static bool is_broken(std::uint8_t state) { return state == static_cast<std::uint8_t>(InteractionState::broken); }
};

}  // namespace cdem
