#include "solver/bisection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/error.hpp"

namespace cdem {
namespace {

int longest_axis_of(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& ids) {
  Vec3 lo = positions[ids[0]], hi = positions[ids[0]];
  for (std::uint32_t i : ids)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], positions[i][d]);
      hi[d] = std::max(hi[d], positions[i][d]);
    }
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (hi[d] - lo[d] > hi[axis] - lo[axis]) axis = d;
  return axis;
}

}  // namespace

Bisection::Bisection(const std::vector<Vec3>& positions, int ranks, std::size_t min_per_rank) {
  const std::size_t n = positions.size();
  if (ranks < 1 || ranks > std::numeric_limits<std::uint16_t>::max())
    throw InputError(fmt::format("{} MPI ranks: expected 1 to {}", ranks, std::numeric_limits<std::uint16_t>::max()));
  min_per_rank = std::max<std::size_t>(1, min_per_rank);  // every part then has at least its ranks' count
  if (ranks > 1 && n < min_per_rank * static_cast<std::size_t>(ranks))
    throw InputError(fmt::format("{} MPI ranks for {} particles: each rank needs at least {} particles of its own "
                                 "(at most {} ranks here); run with fewer ranks (mpirun -n) or a larger specimen",
                                 ranks, n, min_per_rank, std::max<std::size_t>(1, n / min_per_rank)));
  owner_.assign(n, 0);
  if (ranks == 1 || n == 0) return;
  std::vector<std::uint32_t> ids(n);
  std::iota(ids.begin(), ids.end(), 0u);
  split(positions, ids, 0, ranks);
}

int Bisection::split(const std::vector<Vec3>& positions, std::vector<std::uint32_t>& ids, int first, int count) {
  if (count == 1) {
    for (std::uint32_t i : ids) owner_[i] = static_cast<std::uint16_t>(first);
    return -1;
  }
  Cut cut;
  cut.axis = longest_axis_of(positions, ids);
  cut.first = first;
  cut.count = count;
  cut.low_count = count / 2;
  const int axis = cut.axis;
  std::sort(ids.begin(), ids.end(), [&](std::uint32_t i, std::uint32_t j) {
    return positions[i][axis] < positions[j][axis] || (positions[i][axis] == positions[j][axis] && i < j);
  });
  // Parts in proportion to their ranks: each of the `count` ranks within one particle of the mean.
  const std::size_t n_low = ids.size() * static_cast<std::size_t>(cut.low_count) / static_cast<std::size_t>(count);
  cut.plane = 0.5 * (positions[ids[n_low - 1]][axis] + positions[ids[n_low]][axis]);  // halfway between the sides
  std::vector<std::uint32_t> high(ids.begin() + static_cast<std::ptrdiff_t>(n_low), ids.end());
  ids.resize(n_low);
  const int at = static_cast<int>(cuts_.size());
  cuts_.push_back(cut);
  const int low_cuts = split(positions, ids, first, cut.low_count);
  const int high_cuts = split(positions, high, first + cut.low_count, count - cut.low_count);
  cuts_[static_cast<std::size_t>(at)].low = low_cuts;
  cuts_[static_cast<std::size_t>(at)].high = high_cuts;
  return at;
}

int Bisection::rank_at(const Vec3& x, int current) const {
  if (cuts_.empty()) return 0;
  for (int at = 0;;) {
    const Cut& c = cuts_[static_cast<std::size_t>(at)];
    const double v = x[c.axis];
    const bool low = v < c.plane || (!(v > c.plane) && current < c.first + c.low_count);
    const int next = low ? c.low : c.high;
    if (next < 0) return low ? c.first : c.first + c.low_count;
    at = next;
  }
}

}  // namespace cdem
