// A plain linear contact with Coulomb friction, the textbook DEM law (Cundall & Strack 1979): no
// cohesion, no rolling resistance. Fn = Kn (Ra + Rb - D) while the spheres overlap, Fs carried
// incrementally with -Ks dUs and capped at Fn tan(Phi_c). Kn and Ks come from Eq. 2 at the contact
// distance Ra + Rb, like the paper model's contacts, so that a packing keeps its stiffness scale.
// Pairs the assembly links are contacts like any other (the model has no bonds).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

#include "laws/material.hpp"
#include "laws/model_fields.hpp"
#include "laws/pair_geometry.hpp"
#include "laws/shear.hpp"
#include "laws/stiffness.hpp"

namespace cdem {

struct LinearContactModel {
  static constexpr std::string_view name = "linear_contact";
  static constexpr bool bonded = false;

  enum class State : std::uint8_t { apart, contact };
  struct Constants {
    double normal_stiffness = 0;  // Kn, N/m
    double shear_stiffness = 0;   // Ks, N/m
    double contact_distance = 0;  // Ra + Rb, m
  };
  struct History {
    State state = State::apart;
    Vec3 shear_force;  // Fs on b, N
  };
  struct Settings {
    double tan_friction = 0;  // tan(Phi_c)
    StiffnessRule stiffness;  // Eq. 2 at D = Ra + Rb
  };
  struct Stored {};  // the constants follow from the radii alone

  template <class C, class F>
  static constexpr void stored_fields(C&, F&&) {}
  template <class H, class F>
  static constexpr void history_fields(H& h, F&& f) {
    f(h.state);
    f(h.shear_force);
  }
  static constexpr std::array<std::string_view, 2> state_names = {"none", "contact"};
  static constexpr std::array<std::uint8_t, 1> flag_values = {2};

  static Settings settings(const Material& m) {
    return {std::tan(m.friction_angle_contact * std::numbers::pi / 180), stiffness_rule(m)};
  }
  static Stored link_stored(double, double, double) { return {}; }
  static Stored contact_stored(double, double) { return {}; }
  static Constants constants(const Stored&, double ra, double rb, const Settings& s) {
    const InteractionConstants c = interaction_constants<double>(ra, rb, ra + rb, s.stiffness);
    return {c.normal_stiffness, c.shear_stiffness, ra + rb};
  }
  static Constants contact_constants(double ra, double rb, const Material& m) { return constants({}, ra, rb, settings(m)); }
  static Constants link_constants(double ra, double rb, double /*initial_distance*/, const Material& m) {
    return contact_constants(ra, rb, m);
  }
  static History link_history() { return {}; }

  // In the step that creates a contact there is no shear increment (the pair was apart at the
  // start of the step).
  static PairActions evaluate(const PairKinematics& k, const Constants& c, const Settings& s, History& h) {
    const PairGeometry g = pair_geometry(k);
    const double overlap = c.contact_distance - g.distance;
    if (overlap < 0) {
      h = {};
      return pair_actions(g, 0.0, {}, {});
    }
    const double normal_force = c.normal_stiffness * overlap;
    if (h.state == State::apart) {
      h = {State::contact, {}};
      return pair_actions(g, normal_force, {}, {});
    }
    h.shear_force = cap_shear_force(trial_shear_force(k, g, c.shear_stiffness, h.shear_force),
                                    normal_force * s.tan_friction);
    return pair_actions(g, normal_force, h.shear_force, {});
  }

  // 1/2 Kn overlap^2 + |Fs|^2 / (2 Ks): the whole work of the springs, so that an elastic collision
  // without friction conserves kinetic plus elastic energy.
  static double elastic_energy(const Vec3& branch, const Constants& c, const Settings&, const History& h) {
    if (h.state == State::apart) return 0.0;
    const double distance = norm(branch);
    const double overlap = std::max(0.0, c.contact_distance - distance);
    double energy = 0.5 * c.normal_stiffness * overlap * overlap;
    if (c.shear_stiffness > 0) energy += 0.5 * norm2(h.shear_force) / c.shear_stiffness;
    return energy;
  }
  static double dissipated_energy(const Constants&, const Settings&, const History&) { return 0.0; }
  static double damage(const Constants&, const Settings&, const History&) { return 0.0; }
  static PairStiffness stiffness(const Constants& c, const Settings&) { return {c.normal_stiffness, c.shear_stiffness, 0.0}; }
  static std::uint8_t state(const History& h) { return static_cast<std::uint8_t>(h.state); }
  static bool is_contact(std::uint8_t state) { return state == static_cast<std::uint8_t>(State::contact); }
  static bool is_broken(std::uint8_t) { return false; }
};

}  // namespace cdem
