#include "solver/interaction_model.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "laws/models.hpp"

namespace cdem {
namespace {

// The solver's view of model M, with the settings of one material.
template <InteractionModelPolicy M>
class ModelAdapter final : public InteractionModel {
  static_assert(constant_rows<M>().flags == 0, "a model's constants are numbers (no enumeration)");
  static_assert(M::flag_values.size() == history_rows<M>().flags, "flag_values: one entry per history flag");
  static_assert(M::state_names.size() == M::flag_values[0], "state_names: one name per value of the state");

 public:
  explicit ModelAdapter(const Material& m) : settings_(M::settings(m)), layout_(layout_of<M>()) {}

  std::string_view name() const override { return M::name; }
  bool bonded() const override { return M::bonded; }
  InteractionLayout layout() const override { return layout_; }
  std::string_view state_name(std::uint8_t state) const override {
    return state < M::state_names.size() ? M::state_names[state] : std::string_view("invalid");
  }
  bool is_contact(std::uint8_t state) const override { return M::is_contact(state); }
  bool is_broken(std::uint8_t state) const override { return M::is_broken(state); }

  void add_link(InteractionList& list, std::uint32_t a, std::uint32_t b, double ra, double rb,
                double initial_distance) const override {
    list.add<M>(a, b, M::link_stored(ra, rb, initial_distance), M::link_history());
  }
  void add_candidate(InteractionList& list, std::uint32_t a, std::uint32_t b, double ra, double rb) const override {
    list.add<M>(a, b, M::contact_stored(ra, rb), typename M::History{});
  }

  void start_links(InteractionList& links) const override {
    if (!M::bonded) return;
    for (std::size_t k = 0; k < links.size(); ++k)
      if (links.state(k) == 0) links.set_history<M>(k, M::link_history());
  }

  LawEvents evaluate(InteractionList& list, const Particles& p, double dt, LawSweep& sweep, ParticleSums sums,
                     const std::uint8_t* counted) const override {
    return sweep.run(list, sums, [&](std::size_t j, ActionBlock& out, LawEvents& events) {
      evaluate_law_block<M>(list, j, p, settings_, dt, events, out, counted);
    });
  }

  PairStiffness stiffness(const InteractionList& list, std::size_t k, const Radii& radius) const override {
    return M::stiffness(list.constants<M>(k, radius, settings_), settings_);
  }
  double elastic_energy(const InteractionList& list, std::size_t k, const Radii& radius,
                        const Vec3& branch) const override {
    return M::elastic_energy(branch, list.constants<M>(k, radius, settings_), settings_, list.history<M>(k));
  }
  double dissipated_energy(const InteractionList& list, std::size_t k, const Radii& radius) const override {
    return M::dissipated_energy(list.constants<M>(k, radius, settings_), settings_, list.history<M>(k));
  }

  std::string misfit(const InteractionList& list) const override {
    if (!(list.layout == layout_))
      return fmt::format("its interactions are not those of the {} model (records of {}, {}, {} rows; the model's "
                         "{}, {}, {})", M::name, list.layout.constants, list.layout.values, list.layout.flags,
                         layout_.constants, layout_.values, layout_.flags);
    for (std::size_t f = 0; f < layout_.flags && list.size() > 0; ++f)
      for (std::size_t j = 0; j < link_blocks(list.size()); ++j)
        for (std::size_t i = 0; i < kLanes; ++i) {
          const std::uint8_t v = list.history_flags[(j * layout_.flags + f) * kLanes + i];
          if (v >= M::flag_values[f])
            return fmt::format("interaction {} has flag {} = {} (the {} model has {} values)", j * kLanes + i, f, v,
                               M::name, M::flag_values[f]);
        }
    return "";
  }

 private:
  typename M::Settings settings_;
  InteractionLayout layout_;
};

}  // namespace

std::shared_ptr<const InteractionModel> make_interaction_model(const Material& material) {
  std::shared_ptr<const InteractionModel> out;
  InteractionModels::visit(material.model, [&](auto model) {
    out = std::make_shared<ModelAdapter<decltype(model)>>(material);
  });
  if (!out)
    throw InputError(fmt::format("material.model = {}: no such interaction model; expected one of {}", material.model,
                                 InteractionModels::names()));
  return out;
}

}  // namespace cdem
