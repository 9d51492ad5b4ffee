#include "solver/simulation.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include <omp.h>
#include <string>

#include "core/clock.hpp"
#include "core/error.hpp"
#include "core/pair_search.hpp"
#include "solver/integrator.hpp"
#include "solver/time_step.hpp"

namespace cdem {
namespace {


// The link partners of each particle, for excluding linked pairs from the contact candidates.
bool linked(const Adjacency& adj, const InteractionList& links, std::uint32_t i, std::uint32_t j) {
  for (std::uint32_t e = adj.offset[i]; e < adj.offset[i + 1]; ++e) {
    const std::size_t k = Vec3Blocks::interaction(adj.entry[e] >> 1);
    if (links.a[k] == j || links.b[k] == j) return true;
  }
  return false;
}

// Why a snapshot cannot be restored into a simulation of n particles ("" when it can): every
// array the step indexes must have the lengths the step assumes.
std::string snapshot_misfit(const SimulationSnapshot& s, std::size_t n, bool detect_contacts,
                            const InteractionModel& model) {
  if (s.model != model.name())
    return fmt::format("it was taken with the {} interaction model, this simulation has {}", s.model, model.name());
  const Particles& p = s.particles;
  if (p.size() != n) return fmt::format("it holds {} particles, this simulation {}", p.size(), n);
  for (std::size_t len : {p.initial_position.size(), p.velocity.size(), p.angular_velocity.size(), p.rotation.size(),
                          p.force.size(), p.torque.size(), p.radius.size(), p.mass.size(), p.inertia.size(),
                          p.group.size()})
    if (len != n) return "its particle arrays differ in length";
  for (std::uint8_t g : p.group)
    if (g > s.groups.size()) return fmt::format("particle group {} has no velocity group", g);
  for (const InteractionList* list : {&s.links, &s.candidates}) {
    const std::size_t m = list->size();
    if (list->b.size() != m) return "its interaction arrays differ in length";
    const std::size_t blocks = link_blocks(m);
    const InteractionLayout& l = list->layout;
    if (list->constant_blocks.size() != blocks * l.constants * kLanes ||
        list->history_values.size() != blocks * l.values * kLanes ||
        list->history_flags.size() != blocks * l.flags * kLanes || list->force_b.blocks() != blocks ||
        list->torque_a.blocks() != blocks || list->torque_b.blocks() != blocks)
      return "its interaction blocks do not fit its list";
    if (const std::string why = model.misfit(*list); !why.empty()) return why;
    for (std::size_t k = 0; k < m; ++k)
      if (list->a[k] >= n || list->b[k] >= n) return fmt::format("interaction {} names a particle beyond {}", k, n);
  }
  if (detect_contacts && s.position_at_build.size() != n)
    return "it has no Verlet list positions (taken with contact detection off)";
  return "";
}

}  // namespace

Simulation::Simulation(Particles particles, InteractionList links, const Material& material,
                       SolverOptions options, std::vector<VelocityGroup> groups)
    : particles_(std::move(particles)),
      links_(std::move(links)),
      material_(material),
      model_(make_interaction_model(material)),
      options_(options),
      groups_(std::move(groups)),
      governor_(omp_get_max_threads(), options.adaptive_threads) {
  if (links_.size() == 0) links_ = InteractionList(model_->layout());
  if (const std::string why = model_->misfit(links_); !why.empty())
    throw InputError(fmt::format("the links given to the solver do not fit: {}", why));
  model_->start_links(links_);
  candidates_ = InteractionList(model_->layout());
  for (std::uint8_t g : particles_.group)
    if (g > groups_.size())
      throw InputError(fmt::format("particle group {} has no velocity group (only {} defined)", g, groups_.size()));
  link_adjacency_.build(particles_.size(), links_);
  if (options_.detect_contacts)
    rebuild_candidates();
  else
    candidate_adjacency_.build(particles_.size(), candidates_);
  refresh_time_step();
  dt_previous_ = dt_;
}

SimulationSnapshot Simulation::snapshot() const {
  return {std::string(model_->name()), particles_, links_, candidates_, position_at_build_, groups_, ramp_, dt_, dt_critical_, dt_fixed_,
          dt_previous_, time_, steps_, steps_since_refresh_, contacts_created_, failures_, times_};
}

void Simulation::restore(const SimulationSnapshot& s) {
  if (const std::string why = snapshot_misfit(s, particles_.size(), options_.detect_contacts, *model_); !why.empty())
    throw InputError(fmt::format("cannot restore the simulation state: {}", why));
  particles_ = s.particles;
  links_ = s.links;
  candidates_ = s.candidates;
  position_at_build_ = s.position_at_build;
  groups_ = s.groups;
  ramp_ = s.ramp;
  dt_ = s.dt;
  dt_critical_ = s.dt_critical;
  dt_fixed_ = s.dt_fixed;
  dt_previous_ = s.dt_previous;
  time_ = s.time;
  steps_ = s.steps;
  steps_since_refresh_ = s.steps_since_refresh;
  contacts_created_ = s.contacts_created;
  failures_ = s.failures;
  times_ = s.times;
  energy_ = {};
  energy_requested_ = false;
  link_adjacency_.build(particles_.size(), links_);  // in interaction order, as the step built them
  candidate_adjacency_.build(particles_.size(), candidates_);
}

void Simulation::set_fixed_time_step(double dt) {
  dt_fixed_ = dt;
  refresh_time_step();
}

void Simulation::refresh_time_step() {
  const InteractionList* lists[] = {&links_, &candidates_};
  dt_critical_ = cdem::critical_time_step(particles_, lists, 2, *model_);
  if (!std::isfinite(dt_critical_)) dt_critical_ = 0;
  dt_ = dt_fixed_ > 0 ? dt_fixed_ : options_.time_step_safety * dt_critical_;
  if (!(dt_ > 0))
    throw RunError("no time step: no particle is loaded by any interaction (an empty or unlinked specimen?)");
  steps_since_refresh_ = 0;
}

bool Simulation::verlet_needs_rebuild() const {
  const double limit2 = 0.25 * options_.verlet_skin * options_.verlet_skin;
  const long n = static_cast<long>(particles_.size());
  int rebuild = 0;
#pragma omp parallel for schedule(static) reduction(| : rebuild) if (n > options_.min_parallel_items) \
    num_threads(governor_.threads())
  for (long i = 0; i < n; ++i)
    rebuild |= norm2(particles_.position[i] - position_at_build_[i]) > limit2 ? 1 : 0;
  return rebuild != 0;
}

void Simulation::rebuild_candidates() {
  const auto pairs = sphere_pairs_within(particles_.position, particles_.radius, 1.0, options_.verlet_skin);
  InteractionList next(model_->layout());
  next.reserve(pairs.size());
  std::size_t old = 0;  // both lists are sorted by (a, b): merge to keep the live contacts' histories
  for (const SpherePair& p : pairs) {
    if (linked(link_adjacency_, links_, p.a, p.b)) continue;
    while (old < candidates_.size() &&
           (candidates_.a[old] < p.a || (candidates_.a[old] == p.a && candidates_.b[old] < p.b)))
      ++old;
    const bool kept = old < candidates_.size() && candidates_.a[old] == p.a && candidates_.b[old] == p.b;
    if (kept)
      next.append(candidates_, old);
    else
      model_->add_candidate(next, p.a, p.b, particles_.radius[p.a], particles_.radius[p.b]);
  }
  candidates_ = std::move(next);
  candidate_adjacency_.build(particles_.size(), candidates_);
  position_at_build_ = particles_.position;
}

void Simulation::evaluate(InteractionList& list, std::uint64_t& tensile, std::uint64_t& shear,
                          std::uint64_t& created) {
  const LawEvents events = model_->evaluate(list, particles_, dt_previous_, governor_.threads(),
                                            options_.min_parallel_items);
  tensile += events.tensile;
  shear += events.shear;
  created += events.created;
}

void Simulation::gather() {
  const long n = static_cast<long>(particles_.size());
  const InteractionList* lists[] = {&links_, &candidates_};
  const Adjacency* adjs[] = {&link_adjacency_, &candidate_adjacency_};
#pragma omp parallel for schedule(static) if (n > options_.min_parallel_items) num_threads(governor_.threads())
  for (long i = 0; i < n; ++i) {
    Vec3 f, t;
    for (int l = 0; l < 2; ++l) {
      const InteractionList& list = *lists[l];
      const Adjacency& adj = *adjs[l];
      // The side is data, not a branch: a particle's sides follow no pattern, and a mispredicted
      // branch per entry cost more than the sums (gather 0.61 -> 0.52 s in the bench). f + (-1) x
      // is bitwise f - x.
      const double* const torque_of_side[2] = {list.torque_a.data.data(), list.torque_b.data.data()};
      constexpr double sign_of_side[2] = {-1.0, 1.0};
      for (std::uint32_t e = adj.offset[i]; e < adj.offset[i + 1]; ++e) {
        const std::uint32_t entry = adj.entry[e], slot = entry >> 1, side = entry & 1u;
        f += sign_of_side[side] * Vec3Blocks::at_slot(list.force_b.data.data(), slot);
        t += Vec3Blocks::at_slot(torque_of_side[side], slot);
      }
    }
    particles_.force[i] = f;
    particles_.torque[i] = t;
  }
}

void Simulation::step() {
  const auto start = Clock::now();
  auto t0 = start;
  if (options_.detect_contacts && verlet_needs_rebuild()) rebuild_candidates();
  times_.detection += seconds_since(t0);

  t0 = Clock::now();
  std::uint64_t created = 0;
  evaluate(links_, failures_.tensile, failures_.shear, created);
  if (options_.detect_contacts) evaluate(candidates_, failures_.tensile, failures_.shear, created);
  times_.laws += seconds_since(t0);

  t0 = Clock::now();
  gather();
  if (energy_requested_) measure_energy();
  times_.gather += seconds_since(t0);

  t0 = Clock::now();
  const StepMotion motion = integrate_leapfrog(particles_, groups_, ramp_, dt_, options_.local_damping,
                                                   options_.min_parallel_items, governor_.threads());
  times_.integration += seconds_since(t0);
  if (!motion.finite)
    throw RunError(fmt::format("the solution became NaN or infinite at step {} (t = {:.6g} s){}: the time step "
                               "dt = {:.4g} s is unstable (critical estimate {:.4g} s); lower "
                               "solver.time_step_safety", steps_, time_, first_non_finite(), dt_, dt_critical_));
  if (motion.max_relative_travel > options_.max_relative_travel || motion.max_rotation > options_.max_relative_travel)
    throw RunError(fmt::format("unstable integration at step {} (t = {:.6g} s): a particle moved {:.3g} of its "
                               "radius (or turned {:.3g} rad) in one step; the time step dt = {:.4g} s is above the "
                               "stable limit (critical estimate {:.4g} s); lower solver.time_step_safety",
                               steps_, time_, motion.max_relative_travel, motion.max_rotation, dt_, dt_critical_));
  dt_previous_ = dt_;
  contacts_created_ += created;
  time_ += dt_;
  ++steps_;
  if (created > 0 || ++steps_since_refresh_ >= static_cast<std::uint64_t>(options_.time_step_refresh))
    refresh_time_step();
  governor_.step_took(seconds_since(start));
}

// Where a NaN first shows (the error path only: a serial scan): the first interaction whose force
// is not finite, else the first particle.
std::string Simulation::first_non_finite() const {
  for (const InteractionList* list : {&links_, &candidates_})
    for (std::size_t k = 0; k < list->size(); ++k)
      if (!std::isfinite(norm(list->force_b[k])) || !std::isfinite(norm(list->torque_a[k])) ||
          !std::isfinite(norm(list->torque_b[k])))
        return fmt::format(" in the {} between particles {} and {}", list == &links_ ? "link" : "contact", list->a[k],
                           list->b[k]);
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (!std::isfinite(norm(particles_.position[i])) || !std::isfinite(norm(particles_.velocity[i])) ||
        !std::isfinite(norm(particles_.angular_velocity[i])))
      return fmt::format(" at particle {}", i);
  return "";
}

void Simulation::measure_energy() {
  energy_requested_ = false;
  energy_.time = time_;
  energy_.elastic = elastic_energy();
  energy_.kinetic = 0;
  const Particles& p = particles_;
  const double half = 0.5 * dt_previous_;  // v(t) = v(t - dt/2) + dt/2 F(t)/m, the step that led to t
  for (std::size_t i = 0; i < p.size(); ++i) {
    Vec3 v = p.velocity[i] + (half / p.mass[i]) * p.force[i];
    Vec3 w = p.angular_velocity[i] + (half / p.inertia[i]) * p.torque[i];
    if (p.group[i] > 0) {  // prescribed components move at their imposed velocity
      const VelocityGroup& g = groups_[p.group[i] - 1];
      for (int k = 0; k < 3; ++k)
        if (g.prescribe[k]) v[k] = ramp_ * g.velocity[k];
      if (g.fix_rotation) w = {};
    }
    energy_.kinetic += 0.5 * p.mass[i] * norm2(v) + 0.5 * p.inertia[i] * norm2(w);
  }
}

std::size_t Simulation::active_contacts() const {
  std::size_t n = 0;
  for (std::size_t k = 0; k < candidates_.size(); ++k) n += model_->is_contact(candidates_.state(k));
  return n;
}

double Simulation::elastic_energy() const {
  double e = 0;
  for (const InteractionList* list : {&links_, &candidates_})
    for (std::size_t k = 0; k < list->size(); ++k) {
      const double d = norm(particles_.position[list->b[k]] - particles_.position[list->a[k]]);
      e += model_->elastic_energy(*list, k, d);
    }
  return e;
}

Vec3 Simulation::group_force(std::uint8_t group) const {
  Vec3 f;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.group[i] == group) f += particles_.force[i];
  return f;
}

std::vector<double> Simulation::particle_damage() const {
  std::vector<double> broken(particles_.size(), 0.0), total(particles_.size(), 0.0);
  for (std::size_t k = 0; k < links_.size(); ++k) {
    const double b = model_->is_broken(links_.state(k)) ? 1.0 : 0.0;
    for (std::uint32_t i : {links_.a[k], links_.b[k]}) {
      broken[i] += b;
      total[i] += 1;
    }
  }
  for (std::size_t i = 0; i < broken.size(); ++i) broken[i] = total[i] > 0 ? broken[i] / total[i] : 0.0;
  return broken;
}

}  // namespace cdem
