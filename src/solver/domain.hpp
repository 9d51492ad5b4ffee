// A simulation shared by several ranks (docs/design.md "MPI"). Each rank owns the particles of one
// part of the specimen (a box of a recursive bisection); it evaluates every interaction that touches
// a particle it owns, so that a link across two parts is evaluated on both ranks, each keeping the same copy of its history, and
// the forces on an owned particle are summed over its interactions in the order of the one-rank
// list: the same bits on any rank count. The rank that owns an interaction's first particle (the
// lower index) counts it: its events, its energy, its record in a checkpoint.
//
// Storage: every rank keeps the arrays of all particles, indexed as in the specimen; only the
// owned particles and the ghosts (the other ends of the rank's interactions) are current each step.
// A call that needs the whole specimen (a curve row, a snapshot, a checkpoint) gathers it first.
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/communicator.hpp"
#include "core/exact_sum.hpp"
#include "core/vec3.hpp"
#include "solver/bisection.hpp"
#include "solver/interaction_list.hpp"
#include "solver/particles.hpp"

namespace cdem {


class Domain {
 public:
  // One rank owning everything.
  Domain();
  // owner: the rank of each particle (one entry per particle); comm->size() ranks. Particles keep
  // their rank (no migration).
  Domain(std::shared_ptr<const Communicator> comm, std::vector<std::uint16_t> owner);
  // The parts of a recursive coordinate bisection (solver/bisection.hpp), whose particles migrate:
  // a particle that crosses a cut (a plane halfway between the two sides it split) goes to the
  // rank beyond it, with its interactions.
  static Domain bisected(std::shared_ptr<const Communicator> comm, const std::vector<Vec3>& positions,
                         std::size_t min_per_rank = 64);

  const Communicator& comm() const { return *comm_; }
  std::shared_ptr<const Communicator> communicator() const { return comm_; }
  bool distributed() const { return distributed_; }
  int rank() const { return comm_->rank(); }
  bool owns(std::uint32_t i) const { return owner_.empty() || owner_[i] == rank(); }
  const std::vector<std::uint16_t>& owner() const { return owner_; }
  // The owned particles, ascending; null when this rank owns all (the loops then run 0..n-1).
  const std::vector<std::uint32_t>* owned() const { return distributed() ? &owned_ : nullptr; }
  std::size_t owned_count(std::size_t n) const { return distributed() ? owned_.size() : n; }
  // The q-th owned particle (q < owned_count): q itself on one rank.
  std::size_t owned_particle(std::size_t q) const { return distributed() ? owned_[q] : q; }

  // The interactions of `list` that touch an owned particle, in their order; the
  // list itself, uncopied, when it holds no other (a caller that built only this rank's links).
  InteractionList local_part(InteractionList list) const;
  // 1 for each interaction this rank counts (it owns its first particle).
  std::vector<std::uint8_t> counted(const InteractionList& list) const;
  // The whole list of the specimen from every rank's counted interactions, in (a, b) order (each
  // rank's list is sorted so), on the first rank; the others get an empty list (the first rank
  // writes the checkpoint: no rank holds a second copy it does not need). Collective.
  InteractionList whole_list(const InteractionList& local) const;

  // Every particle past a cut to the rank of its part, with its velocities and rotation, and each
  // rank's lists completed with the interactions of its new particles (the positions must be
  // current everywhere). Returns how many particles changed rank. Collective.
  std::size_t migrate(Particles& p, InteractionList& links, InteractionList& candidates);
  std::uint64_t migrations() const { return migrations_; }  // since the start

  // Ghosts: the particles of other ranks that this rank's lists name. Collective.
  void plan_ghosts(std::size_t n_particles, const InteractionList* const* lists, int n_lists);
  // Sends the owned particles' position, velocity and angular velocity to the ranks that hold them
  // as ghosts, and takes the ghosts' from their owners. Collective.
  void exchange_ghosts(Particles& p) const;
  std::size_t ghost_count() const { return ghost_count_; }
  const std::vector<std::vector<std::uint32_t>>& ghosts_by_owner() const { return receive_; }
  std::size_t ghost_bytes_per_step() const { return 9 * sizeof(double) * (ghost_count_ + sent_count_); }

  // Every particle's state current on every rank (position, velocities, rotation, force, torque),
  // or on the first rank only.
  void gather_particles(Particles& p, bool to_all = true) const;
  // The same from this rank's `mine` into `whole` on the first rank (a copy of its own arrays
  // there; null elsewhere, where nothing is copied). Collective.
  void gather_particles_to_first(const Particles& mine, Particles* whole) const;
  // Only the positions. Collective.
  void gather_positions(Particles& p) const;
  // A value per particle, of which only the owned ones are right here, made right everywhere.
  std::vector<double> gather_values(const std::vector<double>& values) const;

  void sum(ExactSum* sums, int count) const;  // every rank gets the total of every rank's sums

 private:
  // The fields of `from`'s owned particles, every rank's, into `into` (null: only sent).
  void gather_fields(const Particles& from, Particles* into, std::span<std::vector<Vec3> Particles::* const> fields,
                     bool to_all) const;

  void set_owners(std::vector<std::uint16_t> owner);
  InteractionList merge_local(const InteractionList& held, const InteractionList& arrived) const;

  std::shared_ptr<const Communicator> comm_;
  bool distributed_ = false;  // comm_->size() > 1, read per particle in the step's loops
  std::vector<std::uint16_t> owner_;
  Bisection parts_;  // no cut: no migration
  std::uint64_t migrations_ = 0;
  std::vector<std::uint32_t> owned_;
  std::vector<std::uint32_t> by_rank_;  // every rank's owned particles, rank after rank: the gather order
  std::vector<int> to_, from_;          // ghost exchange partners
  std::vector<std::vector<std::uint32_t>> send_, receive_;
  std::size_t ghost_count_ = 0, sent_count_ = 0;
};

}  // namespace cdem
