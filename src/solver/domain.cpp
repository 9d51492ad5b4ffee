#include "solver/domain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/error.hpp"

namespace cdem {
namespace {

// One interaction as doubles: a, b, its constant, value and flag rows (indices and flags are small
// integers: exact in a double).
std::size_t record_size(const InteractionLayout& l) { return 2 + l.constants + l.values + l.flags; }

template <class T>
T row_entry(const std::vector<T>& rows, std::size_t n_rows, std::size_t r, std::size_t k) {
  return rows[(k / kLanes * n_rows + r) * kLanes + k % kLanes];
}
template <class T>
T& row_entry(std::vector<T>& rows, std::size_t n_rows, std::size_t r, std::size_t k) {
  return rows[(k / kLanes * n_rows + r) * kLanes + k % kLanes];
}

void pack_record(const InteractionList& list, std::size_t k, std::vector<double>& out) {
  const InteractionLayout& l = list.layout;
  out.push_back(list.a[k]);
  out.push_back(list.b[k]);
  for (std::size_t r = 0; r < l.constants; ++r) out.push_back(row_entry(list.constant_blocks, l.constants, r, k));
  for (std::size_t r = 0; r < l.values; ++r) out.push_back(row_entry(list.history_values, l.values, r, k));
  for (std::size_t r = 0; r < l.flags; ++r) out.push_back(row_entry(list.history_flags, l.flags, r, k));
}

void unpack_record(const double* x, InteractionList& list) {
  const InteractionLayout& l = list.layout;
  list.add_pair(static_cast<std::uint32_t>(x[0]), static_cast<std::uint32_t>(x[1]));
  const std::size_t k = list.size() - 1;
  x += 2;
  for (std::size_t r = 0; r < l.constants; ++r) row_entry(list.constant_blocks, l.constants, r, k) = *x++;
  for (std::size_t r = 0; r < l.values; ++r) row_entry(list.history_values, l.values, r, k) = *x++;
  for (std::size_t r = 0; r < l.flags; ++r) row_entry(list.history_flags, l.flags, r, k) = static_cast<std::uint8_t>(*x++);
}

}  // namespace

Domain::Domain() : comm_(serial_communicator()) {}

Domain::Domain(std::shared_ptr<const Communicator> comm, std::vector<std::uint16_t> owner)
    : comm_(std::move(comm)), distributed_(comm_->size() > 1) {
  set_owners(std::move(owner));
}

void Domain::set_owners(std::vector<std::uint16_t> owner) {
  owner_ = std::move(owner);
  const int size = comm_->size();
  for (std::uint16_t r : owner_)
    if (r >= size) throw std::logic_error(fmt::format("particle owner {} of {} ranks", r, size));
  std::vector<std::vector<std::uint32_t>> of_rank(static_cast<std::size_t>(size));
  for (std::uint32_t i = 0; i < owner_.size(); ++i) of_rank[owner_[i]].push_back(i);
  owned_ = of_rank[static_cast<std::size_t>(rank())];
  by_rank_.clear();
  for (const auto& ids : of_rank) by_rank_.insert(by_rank_.end(), ids.begin(), ids.end());
}

Domain Domain::bisected(std::shared_ptr<const Communicator> comm, const std::vector<Vec3>& positions,
                        std::size_t min_per_rank) {
  Bisection parts(positions, comm->size(), min_per_rank);
  Domain d(std::move(comm), parts.release_owner());
  d.parts_ = std::move(parts);
  return d;
}

std::size_t Domain::migrate(Particles& p, InteractionList& links, InteractionList& candidates) {
  if (!distributed() || parts_.empty()) return 0;
  // Where each particle belongs now: the same verdict on every rank (the positions are gathered).
  // A particle on a cut stays; one strictly past a cut goes to the part it lies in.
  std::vector<std::uint16_t> next = owner_;
  std::vector<std::uint32_t> movers;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    const int r = parts_.rank_at(p.position[i], owner_[i]);
    if (r == owner_[i]) continue;
    next[i] = static_cast<std::uint16_t>(r);
    movers.push_back(i);
  }
  if (movers.empty()) return 0;
  // The movers' velocities and rotation from their old owners; their interactions, which the old
  // owner holds all of, to every rank (each keeps those it now needs).
  std::vector<double> state, records;
  std::vector<std::uint8_t> moving(p.size(), 0);
  for (std::uint32_t i : movers) moving[i] = 1;
  for (std::uint32_t i : movers)
    if (owns(i))
      for (const Vec3* v : {&p.velocity[i], &p.angular_velocity[i], &p.rotation[i]}) state.insert(state.end(), {v->x, v->y, v->z});
  const InteractionList* lists[] = {&links, &candidates};
  for (int l = 0; l < 2; ++l)
    for (std::size_t k = 0; k < lists[l]->size(); ++k) {
      const std::uint32_t a = lists[l]->a[k], b = lists[l]->b[k];
      const bool mine = (moving[a] && owns(a)) || (moving[b] && owns(b));
      if (!mine) continue;
      records.push_back(l);
      pack_record(*lists[l], k, records);
    }
  const std::vector<double> all_state = comm_->all_gather(std::span<const double>(state));
  const std::vector<double> all_records = comm_->all_gather(std::span<const double>(records));
  const double* x = all_state.data();
  for (int r = 0; r < comm_->size(); ++r)
    for (std::uint32_t i : movers)
      if (owner_[i] == r)
        for (Vec3* v : {&p.velocity[i], &p.angular_velocity[i], &p.rotation[i]}) {
          *v = {x[0], x[1], x[2]};
          x += 3;
        }
  set_owners(std::move(next));
  migrations_ += movers.size();
  InteractionList* targets[] = {&links, &candidates};
  for (int l = 0; l < 2; ++l) {
    InteractionList arrived(targets[l]->layout);
    const std::size_t size = record_size(targets[l]->layout);
    for (std::size_t at = 0; at < all_records.size(); at += 1 + size)
      if (static_cast<int>(all_records[at]) == l) unpack_record(all_records.data() + at + 1, arrived);
    *targets[l] = merge_local(*targets[l], arrived);
  }
  return movers.size();
}

// The interactions of `held` and `arrived` that touch an owned particle, each pair once (the copy
// held here first: both copies are the same), in (a, b) order. `held` is in that order already.
InteractionList Domain::merge_local(const InteractionList& held, const InteractionList& arrived) const {
  std::vector<std::uint32_t> order(arrived.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto before = [](const InteractionList& x, std::size_t i, const InteractionList& y, std::size_t j) {
    return x.a[i] < y.a[j] || (x.a[i] == y.a[j] && x.b[i] < y.b[j]);
  };
  std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) { return before(arrived, i, arrived, j); });
  InteractionList out(held.layout);
  out.reserve(held.size() + arrived.size());
  const auto keep = [&](const InteractionList& from, std::size_t k) {
    const bool touches = owns(from.a[k]) || owns(from.b[k]);
    const bool repeated = out.size() > 0 && out.a.back() == from.a[k] && out.b.back() == from.b[k];
    if (touches && !repeated) out.append(from, k);
  };
  std::size_t h = 0, q = 0;
  while (h < held.size() || q < order.size()) {
    const bool take_held = q == order.size() || (h < held.size() && !before(arrived, order[q], held, h));
    if (take_held)
      keep(held, h++);
    else
      keep(arrived, order[q++]);
  }
  return out;
}

InteractionList Domain::local_part(InteractionList list) const {
  bool all_local = true;
  for (std::size_t k = 0; k < list.size() && all_local && distributed(); ++k)
    all_local = owns(list.a[k]) || owns(list.b[k]);
  if (all_local) return list;
  std::size_t held = 0;
  for (std::size_t k = 0; k < list.size(); ++k) held += owns(list.a[k]) || owns(list.b[k]);
  InteractionList out(list.layout);
  out.reserve(held);
  for (std::size_t k = 0; k < list.size(); ++k)
    if (owns(list.a[k]) || owns(list.b[k])) out.append(list, k);
  return out;
}

std::vector<std::uint8_t> Domain::counted(const InteractionList& list) const {
  std::vector<std::uint8_t> c(list.size(), 1);
  if (distributed())
    for (std::size_t k = 0; k < list.size(); ++k) c[k] = owns(std::min(list.a[k], list.b[k])) ? 1 : 0;
  return c;
}

InteractionList Domain::whole_list(const InteractionList& local) const {
  if (!distributed()) return local;
  const std::size_t size = record_size(local.layout);
  std::vector<double> all;
  {
    const std::vector<std::uint8_t> count = counted(local);
    std::vector<double> mine;
    mine.reserve(size * static_cast<std::size_t>(std::count(count.begin(), count.end(), 1)));
    for (std::size_t k = 0; k < local.size(); ++k)
      if (count[k]) pack_record(local, k, mine);
    all = comm_->gather_to_first(std::span<const double>(mine));
  }
  InteractionList out(local.layout);
  if (rank() != 0) return out;
  // The records in (a, b) order, unpacked once: a and b lead each record.
  const std::size_t m = all.size() / size;
  std::vector<std::uint32_t> order(m);
  std::iota(order.begin(), order.end(), 0u);
  const auto key = [&](std::uint32_t q) { return std::pair{all[q * size], all[q * size + 1]}; };
  std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) { return key(i) < key(j); });
  out.reserve(m);
  for (std::uint32_t q : order) unpack_record(all.data() + q * size, out);
  return out;
}

void Domain::plan_ghosts(std::size_t n_particles, const InteractionList* const* lists, int n_lists) {
  if (!distributed()) return;
  std::vector<std::uint8_t> needed(n_particles, 0);
  for (int l = 0; l < n_lists; ++l)
    for (std::size_t k = 0; k < lists[l]->size(); ++k)
      for (std::uint32_t i : {lists[l]->a[k], lists[l]->b[k]})
        if (!owns(i)) needed[i] = 1;
  const int size = comm_->size();
  receive_.assign(static_cast<std::size_t>(size), {});
  std::vector<std::uint32_t> request;  // count, then the ids: what this rank asks of the others
  for (std::uint32_t i = 0; i < n_particles; ++i)
    if (needed[i]) {
      receive_[owner_[i]].push_back(i);
      request.push_back(i);
    }
  ghost_count_ = request.size();
  request.insert(request.begin(), static_cast<std::uint32_t>(request.size()));
  const std::vector<std::uint32_t> all = comm_->all_gather(std::span<const std::uint32_t>(request));
  send_.assign(static_cast<std::size_t>(size), {});
  std::size_t at = 0;
  for (int r = 0; r < size; ++r) {
    const std::size_t count = all[at++];
    for (std::size_t q = 0; q < count; ++q, ++at)
      if (r != rank() && owns(all[at])) send_[static_cast<std::size_t>(r)].push_back(all[at]);
  }
  to_.clear();
  from_.clear();
  sent_count_ = 0;
  for (int r = 0; r < size; ++r) {
    if (!send_[static_cast<std::size_t>(r)].empty()) to_.push_back(r);
    if (!receive_[static_cast<std::size_t>(r)].empty()) from_.push_back(r);
    sent_count_ += send_[static_cast<std::size_t>(r)].size();
  }
}

void Domain::exchange_ghosts(Particles& p) const {
  if (!distributed()) return;
  std::vector<std::vector<double>> out(to_.size()), in(from_.size());
  for (std::size_t t = 0; t < to_.size(); ++t) {
    auto& buf = out[t];
    buf.reserve(9 * send_[static_cast<std::size_t>(to_[t])].size());
    for (std::uint32_t i : send_[static_cast<std::size_t>(to_[t])])
      for (const Vec3* v : {&p.position[i], &p.velocity[i], &p.angular_velocity[i]}) buf.insert(buf.end(), {v->x, v->y, v->z});
  }
  for (std::size_t f = 0; f < from_.size(); ++f) in[f].resize(9 * receive_[static_cast<std::size_t>(from_[f])].size());
  comm_->exchange(to_, out, from_, in);
  for (std::size_t f = 0; f < from_.size(); ++f) {
    const double* x = in[f].data();
    for (std::uint32_t i : receive_[static_cast<std::size_t>(from_[f])])
      for (Vec3* v : {&p.position[i], &p.velocity[i], &p.angular_velocity[i]}) {
        *v = {x[0], x[1], x[2]};
        x += 3;
      }
  }
}

namespace {
using Field = std::vector<Vec3> Particles::*;
constexpr Field kState[] = {&Particles::position, &Particles::velocity, &Particles::angular_velocity,
                            &Particles::rotation, &Particles::force, &Particles::torque};
}  // namespace

void Domain::gather_fields(const Particles& from, Particles* into, std::span<const Field> fields, bool to_all) const {
  std::vector<double> all;
  {
    std::vector<double> mine;
    mine.reserve(3 * fields.size() * owned_.size());
    for (std::uint32_t i : owned_)
      for (const Field f : fields) mine.insert(mine.end(), {(from.*f)[i].x, (from.*f)[i].y, (from.*f)[i].z});
    all = to_all ? comm_->all_gather(std::span<const double>(mine)) : comm_->gather_to_first(std::span<const double>(mine));
  }
  if (into == nullptr) return;
  const double* x = all.data();
  for (std::uint32_t i : by_rank_)
    for (const Field f : fields) {
      (into->*f)[i] = {x[0], x[1], x[2]};
      x += 3;
    }
}

void Domain::gather_particles(Particles& p, bool to_all) const {
  if (!distributed()) return;
  gather_fields(p, to_all || rank() == 0 ? &p : nullptr, kState, to_all);
}

void Domain::gather_particles_to_first(const Particles& mine, Particles* whole) const {
  if (!distributed()) return;
  gather_fields(mine, rank() == 0 ? whole : nullptr, kState, false);
}

void Domain::gather_positions(Particles& p) const {
  if (!distributed()) return;
  gather_fields(p, &p, std::span<const Field>(kState, 1), true);
}

std::vector<double> Domain::gather_values(const std::vector<double>& values) const {
  if (!distributed()) return values;
  std::vector<double> mine;
  mine.reserve(owned_.size());
  for (std::uint32_t i : owned_) mine.push_back(values[i]);
  const std::vector<double> all = comm_->all_gather(std::span<const double>(mine));
  std::vector<double> out(values.size(), 0.0);
  for (std::size_t q = 0; q < by_rank_.size(); ++q) out[by_rank_[q]] = all[q];
  return out;
}

void Domain::sum(ExactSum* sums, int count) const {
  if (!distributed()) return;
  constexpr std::size_t words = ExactSum::kDigits + 1;
  std::vector<std::int64_t> digits(words * static_cast<std::size_t>(count));
  for (int s = 0; s < count; ++s) {
    const auto d = sums[s].digits();
    std::copy(d.begin(), d.end(), digits.begin() + static_cast<std::ptrdiff_t>(words * static_cast<std::size_t>(s)));
  }
  comm_->sum(digits);
  for (int s = 0; s < count; ++s)
    sums[s] = ExactSum::from_digits(std::span<const std::int64_t>(digits).subspan(words * static_cast<std::size_t>(s), words));
}

}  // namespace cdem
