// The explicit DEM solver: detect new contacts (Verlet list with skin), evaluate the laws of every
// interaction, gather forces per particle in a fixed order, integrate. It knows nothing about
// concrete tests: the lab drives it through velocity groups.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/pair_search.hpp"
#include "laws/interaction.hpp"
#include "laws/material.hpp"
#include "solver/domain.hpp"
#include "solver/integrator.hpp"
#include "solver/interaction_list.hpp"
#include "solver/interaction_model.hpp"
#include "solver/particles.hpp"
#include "solver/thread_governor.hpp"

namespace cdem {

struct SolverOptions {
  double local_damping = 0.2;      // Cundall lambda_d
  double time_step_safety = 0.6;   // s in dt = s dt_crit
  double verlet_skin = 5e-4;       // m; candidates within Ra + Rb + skin are checked every step
  bool detect_contacts = true;     // create contacts between never-linked pairs (docs/model.md 1.2)
  double max_relative_travel = 0.05;  // a particle moving more than this fraction of its radius in
                                      // one step means the scheme is unstable
  int time_step_refresh = 1000;    // steps between two time-step recomputations (also on new contacts)
  long min_parallel_items = 2048;  // shorter loops run on the calling thread (same result either way)
  bool adaptive_threads = true;    // the thread count follows the machine's load (solver/thread_governor.hpp)
};

struct PhaseTimes {  // seconds, accumulated
  // laws: the laws and the sums of their actions on the particles; zero_and_energy: zeroing the
  // sums before, and the energy measure when asked for.
  double detection = 0, laws = 0, zero_and_energy = 0, integration = 0;
  double communication = 0;  // with the other MPI ranks (waiting included), also inside the above
};

struct FailureCounts {
  std::uint64_t tensile = 0, shear = 0;
};

// Everything of a Simulation that evolves, as plain data: what a checkpoint saves. The law sweeps'
// plans are left out (they follow from the interaction lists), and so are the material and the options
// (they come from the case) and the energy request and last measured energy (a resumed run asks
// again with request_energy()).
struct SimulationSnapshot {
  std::string model;  // the interaction model's name (material.model)
  Particles particles;
  InteractionList links, candidates;  // pairs, constants, histories
  std::vector<Vec3> position_at_build;  // of the Verlet list (empty without contact detection)
  std::vector<VelocityGroup> groups;
  double ramp = 1, dt = 0, dt_critical = 0, dt_fixed = 0, dt_previous = 0, time = 0;
  std::uint64_t steps = 0, steps_since_refresh = 0, contacts_created = 0;
  FailureCounts failures;
  PhaseTimes times;
};

class Simulation {
 public:
  // links: the initial links of material.model's model (those of a bonded model whose state is 0
  // start as the model's new links); groups: velocity groups referred to by Particles::group (1-based).
  // domain: the ranks that share the simulation and the owner of each particle (solver/domain.hpp);
  // every rank constructs it with the same arguments (or leaves out the links that touch no particle
  // it owns). Links must then be sorted by (a, b).
  Simulation(Particles particles, InteractionList links, const Material& material, SolverOptions options,
             std::vector<VelocityGroup> groups = {}, Domain domain = {});

  // restore() replaces the whole evolving state, so that stepping on goes bitwise as the
  // simulation that took the snapshot would have; the material and options stay this one's.
  // Throws InputError when the snapshot does not fit (another particle count, an interaction
  // naming no particle, arrays of unequal lengths). A pending energy request is dropped.
  // On several ranks both are collective. The snapshot holds the whole specimen, in the one-rank
  // order, on the first rank (the others get its scalars, with no particle and no interaction):
  // any rank count can restore it.
  SimulationSnapshot snapshot() const;
  void restore(const SimulationSnapshot& s);
  void restore(SimulationSnapshot&& s);  // the same, taking the snapshot's arrays (no second copy)
  // The snapshot lent to `use` (a checkpoint writer) without a copy of the state: on one rank the
  // arrays move into it and back, on several the first rank gathers the particles in place. The
  // state is whole again when this returns or throws. Collective on several ranks.
  void lend_snapshot(const std::function<void(const SimulationSnapshot&)>& use);

  void step();
  const ThreadGovernor& threads() const { return governor_; }
  void run(std::uint64_t n_steps) {
    for (std::uint64_t i = 0; i < n_steps; ++i) step();
  }

  // Velocity groups move at ramp * their velocity (ramp in [0, 1] for a smooth start).
  void set_velocity_ramp(double ramp) { ramp_ = ramp; }
  std::vector<VelocityGroup>& groups() { return groups_; }

  // Overrides the time step (tests of stability); 0 returns to the automatic one.
  void set_fixed_time_step(double dt);
  void refresh_time_step();

  double time() const { return time_; }
  double time_step() const { return dt_; }
  double critical_time_step() const { return dt_critical_; }
  std::uint64_t steps() const { return steps_; }
  // On several ranks: the owned particles and the ghosts are current, the others as of the last
  // gather_particles(); the lists hold the interactions of the owned particles.
  const Particles& particles() const { return particles_; }
  Particles& particles() { return particles_; }
  const InteractionList& links() const { return links_; }
  const InteractionList& candidates() const { return candidates_; }  // contact candidates (the Verlet list)
  const LawSweep* link_sweep() const { return link_sweeps_.last(); }  // how the threads shared the links last
  const Domain& domain() const { return domain_; }
  // Makes every particle's state current on every rank (collective; nothing to do on one rank).
  void gather_particles(bool to_all = true) { domain_.gather_particles(particles_, to_all); }  // or to the first rank
  void gather_positions() { domain_.gather_positions(particles_); }  // the same for the positions only
  // These particles' positions are kept current on every rank, step after step (a platen's
  // reference DE, read by the lab at each step).
  void share_positions(std::vector<std::uint32_t> ids) { shared_ = std::move(ids); }

  // The whole specimen's figures below are collective on several ranks, and the same bits on any
  // rank count (exact sums, solver/domain.hpp).
  std::size_t active_contacts() const;
  std::size_t link_count() const;
  std::uint64_t contacts_created() const { return contacts_created_; }  // since the start
  const FailureCounts& failures() const { return failures_; }
  const PhaseTimes& phase_times() const { return times_; }
  const Material& material() const { return material_; }
  const InteractionModel& model() const { return *model_; }

  // Energies at the time t of a force evaluation, when positions, histories and forces agree:
  // elastic energy of the interactions at x(t), kinetic energy with the on-step velocities
  // v(t) = v(t - dt/2) + dt/2 F(t)/m. Measured during the next step() after the request.
  struct Energy {
    double time = 0, kinetic = 0, elastic = 0;
    double total() const { return kinetic + elastic; }
  };
  void request_energy() { energy_requested_ = true; }
  const Energy& energy() const { return energy_; }

  double elastic_energy() const;   // recoverable energy held by all interactions, at x(t + dt)
  double dissipated_energy() const;  // by the links since the start
  Vec3 group_force(std::uint8_t group) const;  // sum of interaction forces on a velocity group
  std::vector<double> particle_damage() const;  // broken / initial links of each particle

 private:
  SimulationSnapshot snapshot_scalars() const;  // the snapshot's scalars, its arrays empty
  std::string first_non_finite() const;
  bool verlet_needs_rebuild() const;  // collective
  bool moved_half_skin() const;
  std::vector<SpherePair> candidate_pairs(const PairFilter& keep) const;
  void rebuild_candidates();
  void adopt_lists();
  void agree_on_step(StepMotion& motion, LawEvents& events);
  int law_ranges(const InteractionList& list) const;  // the law phase's threads for `list`
  void forget_sweeps(bool links_too = true);  // the lists changed
  void zero_sums();    // the owned particles' and the ghosts' forces and torques
  void measure_energy();

  Particles particles_;
  InteractionList links_, candidates_;
  std::vector<std::uint8_t> link_counted_, candidate_counted_;  // 1: this rank counts it (empty: one rank, all)
  static bool counts(const std::vector<std::uint8_t>& counted, std::size_t k) { return counted.empty() || counted[k]; }
  LawSweepPlans link_sweeps_, candidate_sweeps_;  // how the law phase's threads share each list
  Domain domain_;
  std::vector<std::uint32_t> shared_;
  bool rebuild_due_ = false;  // several ranks: the last step's verdict of verlet_needs_rebuild()
  Material material_;
  std::shared_ptr<const InteractionModel> model_;
  SolverOptions options_;
  std::vector<VelocityGroup> groups_;
  std::vector<Vec3> position_at_build_;
  double ramp_ = 1;
  double dt_ = 0, dt_critical_ = 0, dt_fixed_ = 0, dt_previous_ = 0, time_ = 0;
  std::uint64_t steps_ = 0, steps_since_refresh_ = 0, contacts_created_ = 0;
  FailureCounts failures_;
  Energy energy_;
  bool energy_requested_ = false;
  PhaseTimes times_;
  ThreadGovernor governor_;
};

}  // namespace cdem
