// The interaction models cdem knows, selected by the case key `material.model` (and in a law file).
// A model is a policy type; the solver, the checkpoint and `cdem law` are generic over it. To add
// one: write it in laws/ with the members InteractionModelPolicy asks for, with its two-sphere
// tests, and list it in InteractionModels below.
#pragma once
#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>

#include "laws/cohesive_mtl_model.hpp"
#include "laws/linear_contact_model.hpp"
#include "laws/material.hpp"

namespace cdem {

// What a model declares. Stored and History are plain records whose fields stored_fields and
// history_fields visit (Vec3, double or a one-byte enumeration each; the first enumeration of the
// history is the state, 0 meaning "not interacting": laws/model_fields.hpp). Stored is what the
// solver keeps of an interaction's constants; constants() rebuilds the Constants the laws take
// from it, the two radii and the settings.
template <class M>
concept InteractionModelPolicy =
    requires(const PairKinematics& k, typename M::Constants c, const typename M::Stored& st, typename M::History h, const typename M::Settings& s,
             const Material& m, double x, const Vec3& v, std::uint8_t state) {
      { M::name } -> std::convertible_to<std::string_view>;
      { M::bonded } -> std::convertible_to<bool>;
      { M::settings(m) } -> std::same_as<typename M::Settings>;
      { M::link_stored(x, x, x) } -> std::same_as<typename M::Stored>;
      { M::contact_stored(x, x) } -> std::same_as<typename M::Stored>;
      { M::constants(st, x, x, s) } -> std::same_as<typename M::Constants>;
      { M::link_constants(x, x, x, m) } -> std::same_as<typename M::Constants>;
      { M::contact_constants(x, x, m) } -> std::same_as<typename M::Constants>;
      { M::link_history() } -> std::same_as<typename M::History>;
      { M::evaluate(k, c, s, h) } -> std::same_as<PairActions>;
      { M::elastic_energy(v, c, s, h) } -> std::same_as<double>;
      { M::dissipated_energy(c, s, h) } -> std::same_as<double>;
      { M::damage(c, s, h) } -> std::same_as<double>;
      { M::stiffness(c, s) } -> std::same_as<PairStiffness>;
      { M::state(h) } -> std::same_as<std::uint8_t>;
      { M::is_contact(state) } -> std::same_as<bool>;
      { M::is_broken(state) } -> std::same_as<bool>;
      M::state_names.size();
      M::flag_values.size();
    };

// Optional: the eight-at-once path of a model (the scalar evaluate is used for every lane without it).
template <class M>
concept HasLanes = requires(const BlockPairs& p, const BlockRows& r, const typename M::Settings& s) {
  { M::evaluate_lanes(p, r, s) } -> std::same_as<unsigned>;
};

template <InteractionModelPolicy... M>
struct ModelList {
  // Calls f with a default M of the list whose name is `name`; false when none is.
  template <class F>
  static bool visit(std::string_view name, F&& f) {
    return ((M::name == name ? (f(M{}), true) : false) || ...);
  }
  template <class F>
  static void visit_all(F&& f) {
    (f(M{}), ...);
  }
  static std::string names() {
    std::string out;
    const auto add = [&out](std::string_view name) {
      if (!out.empty()) out += ", ";
      out += name;
    };
    (add(M::name), ...);
    return out;
  }
};

using InteractionModels = ModelList<CohesiveMtlModel, LinearContactModel>;

inline bool is_interaction_model(std::string_view name) {
  return InteractionModels::visit(name, [](auto) {});
}

}  // namespace cdem
