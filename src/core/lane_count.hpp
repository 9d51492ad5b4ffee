// How many interactions the laws' hot path takes at once: the width of the packs of core/lanes.hpp
// and of the blocks the solver stores interactions in (solver/interaction_list.hpp).
#pragma once

namespace cdem {

inline constexpr int kLanes = 8;

}  // namespace cdem
