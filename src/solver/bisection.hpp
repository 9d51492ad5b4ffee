// Recursive coordinate bisection of a specimen's particles among ranks (Berger & Bokhari, IEEE
// Trans. Computers 36(5), 1987): the particles are cut in two across the longest side of their
// bounding box, in proportion to the ranks each side gets, and each side again, until every part
// has one rank. Slabs leave each rank two faces as wide as the specimen; boxes keep the faces, and
// so the ghosts, few when the ranks are many (docs/performance.md "Several ranks").
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "core/vec3.hpp"

namespace cdem {

class Bisection {
 public:
  Bisection() = default;  // one rank: no cut
  // The owner of each particle, and the cuts that found them. Each of `ranks` parts holds n / ranks
  // particles within one (ties by position, then by index). Throws InputError when a part would
  // hold fewer than `min_per_rank` particles.
  Bisection(const std::vector<Vec3>& positions, int ranks, std::size_t min_per_rank = 64);

  const std::vector<std::uint16_t>& owner() const { return owner_; }
  std::vector<std::uint16_t> release_owner() { return std::move(owner_); }  // owner() is empty after
  bool empty() const { return cuts_.empty(); }
  // The rank whose part holds x: down the cuts, below a plane to its low side, above it to its
  // high side, and on it to the side of `current` (a particle on a plane stays where it is).
  int rank_at(const Vec3& x, int current) const;

 private:
  // Ranks [first, first + count) split at `plane` along `axis`: [first, first + low_count) below.
  struct Cut {
    int axis = 0;
    double plane = 0;
    int first = 0, count = 0, low_count = 0;
    int low = -1, high = -1;  // the cuts of each side, -1 for a side of one rank
  };
  int split(const std::vector<Vec3>& positions, std::vector<std::uint32_t>& ids, int first, int count);

  std::vector<std::uint16_t> owner_;
  std::vector<Cut> cuts_;  // the first one splits all ranks
};

}  // namespace cdem
