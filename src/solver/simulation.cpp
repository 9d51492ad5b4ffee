#include "solver/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <omp.h>
#include <string>

#include "core/clock.hpp"
#include "core/error.hpp"
#include "core/exact_sum.hpp"
#include "core/pair_search.hpp"
#include "solver/integrator.hpp"
#include "solver/time_step.hpp"

namespace cdem {
namespace {

bool sorted_by_pair(const InteractionList& list) {
  for (std::size_t k = 1; k < list.size(); ++k)
    if (list.a[k - 1] > list.a[k] || (list.a[k - 1] == list.a[k] && list.b[k - 1] >= list.b[k])) return false;
  return true;
}

// Whether two particles are linked, for keeping linked pairs out of the contact candidates. Links
// in (a, b) order with a < b, as the assembly and the ranks keep them, are searched among those of
// their first particle (4 bytes a particle); any other list is indexed by both ends.
class LinkLookup {
 public:
  LinkLookup(const InteractionList& links, std::size_t n) : links_(links) {
    ordered_ = sorted_by_pair(links);
    for (std::size_t k = 0; k < links.size() && ordered_; ++k) ordered_ = links.a[k] < links.b[k];
    offset_.assign(n + 1, 0);
    for (std::size_t k = 0; k < links.size(); ++k) {
      ++offset_[links.a[k] + 1];
      if (!ordered_) ++offset_[links.b[k] + 1];
    }
    for (std::size_t i = 0; i < n; ++i) offset_[i + 1] += offset_[i];
    if (ordered_) return;
    entry_.resize(offset_.back());
    std::vector<std::uint32_t> fill(offset_.begin(), offset_.end() - 1);
    for (std::uint32_t k = 0; k < links.size(); ++k)
      for (std::uint32_t i : {links.a[k], links.b[k]}) entry_[fill[i]++] = k;
  }
  bool operator()(std::uint32_t i, std::uint32_t j) const {
    if (ordered_) {
      const std::uint32_t lo = std::min(i, j), hi = std::max(i, j);
      const auto first = links_.b.begin() + offset_[lo], last = links_.b.begin() + offset_[lo + 1];
      return std::binary_search(first, last, hi);
    }
    for (std::uint32_t e = offset_[i]; e < offset_[i + 1]; ++e)
      if (links_.a[entry_[e]] == j || links_.b[entry_[e]] == j) return true;
    return false;
  }

 private:
  const InteractionList& links_;
  bool ordered_ = true;
  std::vector<std::uint32_t> offset_, entry_;
};

// Why a snapshot cannot be restored into a simulation of n particles ("" when it can): every
// array the step indexes must have the lengths the step assumes.
std::string snapshot_misfit(const SimulationSnapshot& s, std::size_t n, bool detect_contacts,
                            const InteractionModel& model) {
  if (s.model != model.name())
    return fmt::format("it was taken with the {} interaction model, this simulation has {}", s.model, model.name());
  const Particles& p = s.particles;
  if (p.size() != n) return fmt::format("it holds {} particles, this simulation {}", p.size(), n);
  for (std::size_t len : {p.initial_position.size(), p.velocity.size(), p.angular_velocity.size(), p.rotation.size(),
                          p.force.size(), p.torque.size(), p.radius.size(), p.group.size()})
    if (len != n) return "its particle arrays differ in length";
  if (!(p.density > 0) || !(p.rotational_inertia_scale > 0) || !std::isfinite(p.density * p.rotational_inertia_scale))
    return fmt::format("its density ({} kg/m^3) or rotational inertia scale ({}) is not a positive number", p.density,
                       p.rotational_inertia_scale);
  for (std::uint8_t g : p.group)
    if (g > s.groups.size()) return fmt::format("particle group {} has no velocity group", g);
  for (const InteractionList* list : {&s.links, &s.candidates}) {
    const std::size_t m = list->size();
    if (list->b.size() != m) return "its interaction arrays differ in length";
    const std::size_t blocks = link_blocks(m);
    const InteractionLayout& l = list->layout;
    if (list->constant_blocks.size() != blocks * l.constants * kLanes ||
        list->history_values.size() != blocks * l.values * kLanes ||
        list->history_flags.size() != blocks * l.flags * kLanes)
      return "its interaction blocks do not fit its list";
    if (const std::string why = model.misfit(*list); !why.empty()) return why;
    for (std::size_t k = 0; k < m; ++k) {
      if (list->a[k] >= n || list->b[k] >= n) return fmt::format("interaction {} names a particle beyond {}", k, n);
      if (list->a[k] == list->b[k]) return fmt::format("interaction {} joins particle {} to itself", k, list->a[k]);
    }
  }
  if (detect_contacts && s.position_at_build.size() != n)
    return "it has no Verlet list positions (taken with contact detection off)";
  return "";
}

void add_events(LawEvents& total, const LawEvents& e) {
  total.tensile += e.tensile;
  total.shear += e.shear;
  total.created += e.created;
}

}  // namespace

Simulation::Simulation(Particles particles, InteractionList links, const Material& material,
                       SolverOptions options, std::vector<VelocityGroup> groups, Domain domain)
    : particles_(std::move(particles)),
      links_(std::move(links)),
      domain_(std::move(domain)),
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
  if (domain_.distributed()) {
    if (domain_.owner().size() != particles_.size())
      throw std::logic_error("a domain needs the owner of every particle");
    if (!sorted_by_pair(links_)) throw std::logic_error("links shared by ranks must be sorted by (a, b)");
    links_ = domain_.local_part(std::move(links_));
  }
  adopt_lists();
  if (options_.detect_contacts) rebuild_candidates();
  refresh_time_step();
  dt_previous_ = dt_;
}

SimulationSnapshot Simulation::snapshot_scalars() const {
  return {std::string(model_->name()), {}, {}, {}, {}, groups_, ramp_, dt_, dt_critical_, dt_fixed_, dt_previous_,
          time_, steps_, steps_since_refresh_, contacts_created_, failures_, times_};
}

SimulationSnapshot Simulation::snapshot() const {
  const bool whole_here = domain_.rank() == 0;  // several ranks: the first holds the whole and writes it
  SimulationSnapshot s = snapshot_scalars();
  if (whole_here) s.particles = particles_;
  s.links = domain_.whole_list(links_);
  s.candidates = domain_.whole_list(candidates_);
  s.position_at_build = position_at_build_;
  domain_.gather_particles_to_first(particles_, whole_here ? &s.particles : nullptr);
  return s;
}

void Simulation::lend_snapshot(const std::function<void(const SimulationSnapshot&)>& use) {
  const bool whole_here = domain_.rank() == 0, distributed = domain_.distributed();
  SimulationSnapshot s = snapshot_scalars();
  if (distributed) {
    s.links = domain_.whole_list(links_);
    s.candidates = domain_.whole_list(candidates_);
    domain_.gather_particles(particles_, false);  // the others' entries here are read by no step
  } else {
    s.links = std::move(links_);
    s.candidates = std::move(candidates_);
  }
  if (whole_here) s.particles = std::move(particles_);
  s.position_at_build = std::move(position_at_build_);
  struct GiveBack {  // even when `use` throws
    Simulation& sim;
    SimulationSnapshot& s;
    bool whole_here, distributed;
    ~GiveBack() {
      if (whole_here) sim.particles_ = std::move(s.particles);
      if (!distributed) {
        sim.links_ = std::move(s.links);
        sim.candidates_ = std::move(s.candidates);
      }
      sim.position_at_build_ = std::move(s.position_at_build);
    }
  } give_back{*this, s, whole_here, distributed};
  use(s);
}

// The lists just set: what this rank counts, how the threads share them, the ghosts they need.
void Simulation::adopt_lists() {
  // One rank counts everything: no flags then (a byte a link).
  link_counted_ = domain_.distributed() ? domain_.counted(links_) : std::vector<std::uint8_t>{};
  candidate_counted_ = domain_.distributed() ? domain_.counted(candidates_) : std::vector<std::uint8_t>{};
  forget_sweeps();
  const InteractionList* lists[] = {&links_, &candidates_};
  domain_.plan_ghosts(particles_.size(), lists, 2);
  domain_.exchange_ghosts(particles_);
  rebuild_due_ = options_.detect_contacts && !position_at_build_.empty() && verlet_needs_rebuild();
}

void Simulation::restore(const SimulationSnapshot& s) { restore(SimulationSnapshot(s)); }

void Simulation::restore(SimulationSnapshot&& s) {
  if (const std::string why = snapshot_misfit(s, particles_.size(), options_.detect_contacts, *model_); !why.empty())
    throw InputError(fmt::format("cannot restore the simulation state: {}", why));
  links_ = {};  // this state goes before the snapshot's is taken apart: never both whole in memory
  candidates_ = {};
  particles_ = std::move(s.particles);
  links_ = domain_.local_part(std::move(s.links));
  candidates_ = domain_.local_part(std::move(s.candidates));
  position_at_build_ = std::move(s.position_at_build);
  groups_ = std::move(s.groups);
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
  adopt_lists();
}

void Simulation::set_fixed_time_step(double dt) {
  dt_fixed_ = dt;
  refresh_time_step();
}

void Simulation::refresh_time_step() {
  const InteractionList* lists[] = {&links_, &candidates_};
  double least[] = {-cdem::critical_time_step(particles_, lists, 2, *model_, domain_.owned())};
  domain_.comm().max(least);  // the smallest over the ranks: a min is exact in any order
  dt_critical_ = -least[0];
  if (!std::isfinite(dt_critical_)) dt_critical_ = 0;
  dt_ = dt_fixed_ > 0 ? dt_fixed_ : options_.time_step_safety * dt_critical_;
  if (!(dt_ > 0))
    throw RunError("no time step: no particle is loaded by any interaction (an empty or unlinked specimen?)");
  steps_since_refresh_ = 0;
}

bool Simulation::verlet_needs_rebuild() const {
  const bool any = moved_half_skin();
  if (!domain_.distributed()) return any;
  double most[] = {any ? 1.0 : 0.0};
  domain_.comm().max(most);
  return most[0] != 0;
}

// Whether a particle of this rank has moved half the Verlet skin since the list was built.
bool Simulation::moved_half_skin() const {
  const double limit2 = 0.25 * options_.verlet_skin * options_.verlet_skin;
  const long n = static_cast<long>(domain_.owned_count(particles_.size()));
  int rebuild = 0;
#pragma omp parallel for schedule(static) reduction(| : rebuild) if (n > options_.min_parallel_items) \
    num_threads(governor_.threads())
  for (long q = 0; q < n; ++q) {
    const std::size_t i = domain_.owned_particle(static_cast<std::size_t>(q));
    rebuild |= norm2(particles_.position[i] - position_at_build_[i]) > limit2 ? 1 : 0;
  }
  return rebuild != 0;
}

// The pairs within reach of the owned particles that `keep` keeps, in (a, b) order: on several
// ranks, the search runs over the particles near this rank's part, with the whole specimen's
// largest radius.
std::vector<SpherePair> Simulation::candidate_pairs(const PairFilter& keep) const {
  const Particles& p = particles_;
  if (!domain_.distributed()) return sphere_pairs_within(p.position, p.radius, 1.0, options_.verlet_skin, 0, keep);
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  const double margin = (2 * r_max + options_.verlet_skin) * (1 + 1e-9);  // rounding never loses a pair
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -1.0 * lo;
  for (std::uint32_t i : *domain_.owned())
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p.position[i][d] - margin);
      hi[d] = std::max(hi[d], p.position[i][d] + margin);
    }
  std::vector<std::uint32_t> near;  // ascending, so that the pairs stay in (a, b) order
  std::vector<Vec3> centre;
  std::vector<double> radius;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    if (x.x < lo.x || x.x > hi.x || x.y < lo.y || x.y > hi.y || x.z < lo.z || x.z > hi.z) continue;
    near.push_back(i);
    centre.push_back(x);
    radius.push_back(p.radius[i]);
  }
  std::vector<SpherePair> pairs = sphere_pairs_within(
      centre, radius, 1.0, options_.verlet_skin, r_max, [&](std::uint32_t qa, std::uint32_t qb) {
        const std::uint32_t a = near[qa], b = near[qb];
        return (domain_.owns(a) || domain_.owns(b)) && keep(a, b);
      });
  for (SpherePair& q : pairs) q = {near[q.a], near[q.b], q.distance};
  return pairs;
}

void Simulation::rebuild_candidates() {
  domain_.gather_positions(particles_);  // the search looks at every particle near the part
  domain_.migrate(particles_, links_, candidates_);
  const LinkLookup linked(links_, particles_.size());
  // Most pairs within the skin are links: kept out as they are found, never held.
  const auto pairs = candidate_pairs([&](std::uint32_t a, std::uint32_t b) { return !linked(a, b); });
  InteractionList next(model_->layout());
  next.reserve(pairs.size());
  std::size_t old = 0;  // both lists are sorted by (a, b): merge to keep the live contacts' histories
  for (const SpherePair& p : pairs) {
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
  position_at_build_ = particles_.position;
  if (domain_.distributed()) {
    adopt_lists();  // new ghosts, and their velocities
  } else {
    forget_sweeps(false);
  }
}

int Simulation::law_ranges(const InteractionList& list) const {
  return static_cast<long>(list.size()) > options_.min_parallel_items ? governor_.threads() : 1;
}

void Simulation::forget_sweeps(bool links_too) {
  if (links_too) link_sweeps_.forget();
  candidate_sweeps_.forget();
}

void Simulation::zero_sums() {
  const long n = static_cast<long>(domain_.owned_count(particles_.size()));
#pragma omp parallel for schedule(static) if (n > options_.min_parallel_items) num_threads(governor_.threads())
  for (long q = 0; q < n; ++q) {
    const std::size_t i = domain_.owned_particle(static_cast<std::size_t>(q));
    particles_.force[i] = {};
    particles_.torque[i] = {};
  }
  for (const auto& ghosts : domain_.ghosts_by_owner())  // summed too, partly: read by no step, never sent
    for (std::uint32_t i : ghosts) {
      particles_.force[i] = {};
      particles_.torque[i] = {};
    }
}

void Simulation::step() {
  const auto start = Clock::now();
  const double communication_before = domain_.comm().seconds();
  auto t0 = start;
  const bool shared = domain_.distributed();
  if (options_.detect_contacts && (shared ? rebuild_due_ : verlet_needs_rebuild())) rebuild_candidates();
  times_.detection += seconds_since(t0);

  t0 = Clock::now();
  zero_sums();
  LawSweep& link_sweep = link_sweeps_.for_ranges(links_, particles_.size(), law_ranges(links_));
  LawSweep& candidate_sweep = candidate_sweeps_.for_ranges(candidates_, particles_.size(), law_ranges(candidates_));
  times_.zero_and_energy += seconds_since(t0);

  t0 = Clock::now();
  const ParticleSums sums{particles_.force.data(), particles_.torque.data()};
  LawEvents events = model_->evaluate(links_, particles_, dt_previous_, link_sweep, sums,
                                      shared ? link_counted_.data() : nullptr);
  if (options_.detect_contacts)
    add_events(events, model_->evaluate(candidates_, particles_, dt_previous_, candidate_sweep, sums,
                                        shared ? candidate_counted_.data() : nullptr));
  times_.laws += seconds_since(t0);

  t0 = Clock::now();
  if (energy_requested_) measure_energy();
  times_.zero_and_energy += seconds_since(t0);

  t0 = Clock::now();
  StepMotion motion = integrate_leapfrog(particles_, groups_, ramp_, dt_, options_.local_damping,
                                         options_.min_parallel_items, governor_.threads(), domain_.owned());
  times_.integration += seconds_since(t0);
  if (shared) agree_on_step(motion, events);
  failures_.tensile += events.tensile;
  failures_.shear += events.shear;
  const std::uint64_t created = events.created;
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
  if (shared) times_.communication += domain_.comm().seconds() - communication_before;
  governor_.step_took(seconds_since(start));
}

// The ranks' motions and events made one, whether the next step rebuilds the Verlet list decided,
// the ghosts and shared positions brought up to date: one reduction and one exchange a step.
void Simulation::agree_on_step(StepMotion& motion, LawEvents& events) {
  const bool moved = options_.detect_contacts && moved_half_skin();
  std::vector<double> most = {motion.max_relative_travel, motion.max_rotation, motion.finite ? 0.0 : 1.0,
                              moved ? 1.0 : 0.0};
  constexpr double none = -std::numeric_limits<double>::infinity();  // max(x, -inf) is x, bit for bit
  for (std::uint32_t i : shared_)
    for (int d = 0; d < 3; ++d) most.push_back(domain_.owns(i) ? particles_.position[i][d] : none);
  std::int64_t counts[] = {static_cast<std::int64_t>(events.tensile), static_cast<std::int64_t>(events.shear),
                           static_cast<std::int64_t>(events.created)};
  domain_.comm().max_and_sum(most, counts);
  motion = {most[0], most[1], most[2] == 0};
  rebuild_due_ = most[3] != 0;
  for (std::size_t s = 0; s < shared_.size(); ++s)
    particles_.position[shared_[s]] = {most[4 + 3 * s], most[5 + 3 * s], most[6 + 3 * s]};
  events = {static_cast<std::uint64_t>(counts[0]), static_cast<std::uint64_t>(counts[1]),
            static_cast<std::uint64_t>(counts[2])};
  domain_.exchange_ghosts(particles_);
}

// Where a NaN first shows (the error path only: a serial scan): the first interaction whose
// history it reached (a law that met it keeps it there: the actions themselves are not stored),
// else the first particle.
std::string Simulation::first_non_finite() const {
  for (const InteractionList* list : {&links_, &candidates_}) {
    const std::size_t rows = list->layout.values;
    for (std::size_t k = 0; k < list->size(); ++k)
      for (std::size_t r = 0; r < rows; ++r)
        if (!std::isfinite(list->history_values[(k / kLanes * rows + r) * kLanes + k % kLanes]))
          return fmt::format(" in the {} between particles {} and {}", list == &links_ ? "link" : "contact",
                             list->a[k], list->b[k]);
  }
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
  ExactSum kinetic;
  const Particles& p = particles_;
  const double half = 0.5 * dt_previous_;  // v(t) = v(t - dt/2) + dt/2 F(t)/m, the step that led to t
  const MassRule rule = p.mass_rule();
  for (std::size_t q = 0; q < domain_.owned_count(p.size()); ++q) {
    const std::size_t i = domain_.owned_particle(q);
    const double m = rule.mass(p.radius[i]), inertia = rule.inertia(p.radius[i]);
    Vec3 v = p.velocity[i] + (half / m) * p.force[i];
    Vec3 w = p.angular_velocity[i] + (half / inertia) * p.torque[i];
    if (p.group[i] > 0) {  // prescribed components move at their imposed velocity
      const VelocityGroup& g = groups_[p.group[i] - 1];
      for (int k = 0; k < 3; ++k)
        if (g.prescribe[k]) v[k] = ramp_ * g.velocity[k];
      if (g.fix_rotation) w = {};
    }
    kinetic.add(0.5 * m * norm2(v) + 0.5 * inertia * norm2(w));
  }
  domain_.sum(&kinetic, 1);
  energy_.kinetic = kinetic.value();
}

std::size_t Simulation::active_contacts() const {
  std::int64_t n[] = {0};
  for (std::size_t k = 0; k < candidates_.size(); ++k)
    n[0] += counts(candidate_counted_, k) && model_->is_contact(candidates_.state(k));
  domain_.comm().sum(n);
  return static_cast<std::size_t>(n[0]);
}

std::size_t Simulation::link_count() const {
  std::int64_t n[] = {link_counted_.empty() ? static_cast<std::int64_t>(links_.size())
                                            : static_cast<std::int64_t>(std::count(link_counted_.begin(), link_counted_.end(), 1))};
  domain_.comm().sum(n);
  return static_cast<std::size_t>(n[0]);
}

double Simulation::elastic_energy() const {
  ExactSum e;
  for (const auto& [list, counted] : {std::pair{&links_, &link_counted_}, std::pair{&candidates_, &candidate_counted_}})
    for (std::size_t k = 0; k < list->size(); ++k) {
      if (!counts(*counted, k)) continue;
      const Vec3 branch = particles_.position[list->b[k]] - particles_.position[list->a[k]];
      e.add(model_->elastic_energy(*list, k, particles_.radius, branch));
    }
  domain_.sum(&e, 1);
  return e.value();
}

double Simulation::dissipated_energy() const {
  ExactSum e;
  for (std::size_t k = 0; k < links_.size(); ++k)
    if (counts(link_counted_, k)) e.add(model_->dissipated_energy(links_, k, particles_.radius));
  domain_.sum(&e, 1);
  return e.value();
}

Vec3 Simulation::group_force(std::uint8_t group) const {
  ExactSum f[3];
  for (std::size_t q = 0; q < domain_.owned_count(particles_.size()); ++q) {
    const std::size_t i = domain_.owned_particle(q);
    if (particles_.group[i] != group) continue;
    for (int d = 0; d < 3; ++d) f[d].add(particles_.force[i][d]);
  }
  domain_.sum(f, 3);
  return {f[0].value(), f[1].value(), f[2].value()};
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
  return domain_.gather_values(broken);  // an owned particle has all its links here
}

}  // namespace cdem
