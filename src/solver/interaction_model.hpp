// The solver's view of an interaction model (laws/models.hpp): one object, chosen by the case's
// `material.model`, that evaluates, measures and checks the interaction lists of that model. It
// hides the model's types behind virtual calls taken once per list and step (or per interaction
// off the hot path), so that the solver and the lab are not templates.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "laws/material.hpp"
#include "laws/pair.hpp"
#include "solver/interaction_list.hpp"
#include "solver/law_blocks.hpp"
#include "solver/law_sweep.hpp"
#include "solver/particles.hpp"

namespace cdem {

class InteractionModel {
 public:
  virtual ~InteractionModel() = default;
  virtual std::string_view name() const = 0;
  virtual bool bonded() const = 0;
  virtual InteractionLayout layout() const = 0;
  virtual std::string_view state_name(std::uint8_t state) const = 0;
  virtual bool is_contact(std::uint8_t state) const = 0;
  virtual bool is_broken(std::uint8_t state) const = 0;

  // A link of the assembly (stress-free at initial_distance) or a contact candidate, appended.
  virtual void add_link(InteractionList& list, std::uint32_t a, std::uint32_t b, double ra, double rb,
                        double initial_distance) const = 0;
  virtual void add_candidate(InteractionList& list, std::uint32_t a, std::uint32_t b, double ra,
                             double rb) const = 0;
  // Links whose state is 0 get the model's history of a new link (a bonded model's links start
  // linked whatever history they were given).
  virtual void start_links(InteractionList& links) const = 0;

  // Every interaction of `list` over one step, in blocks, over the sweep's threads (planned for
  // this list), each one's actions added to `sums`: the same bits for any thread count.
  // counted: the weight of each interaction's events (null: all 1).
  virtual LawEvents evaluate(InteractionList& list, const Particles& p, double dt, LawSweep& sweep, ParticleSums sums,
                             const std::uint8_t* counted = nullptr) const = 0;

  // Interaction k's stiffnesses and energies; its constants follow from its particles' radii.
  using Radii = std::vector<double>;
  virtual PairStiffness stiffness(const InteractionList& list, std::size_t k, const Radii& radius) const = 0;
  virtual double elastic_energy(const InteractionList& list, std::size_t k, const Radii& radius,
                                const Vec3& branch) const = 0;  // branch: b's centre less a's
  virtual double dissipated_energy(const InteractionList& list, std::size_t k, const Radii& radius) const = 0;
  // Why the list's records are not this model's ("" when they are): its layout, a flag out of range.
  virtual std::string misfit(const InteractionList& list) const = 0;
};

// The model `material.model` names, with the material's settings. Throws InputError for a name
// no model has.
std::shared_ptr<const InteractionModel> make_interaction_model(const Material& material);

}  // namespace cdem
