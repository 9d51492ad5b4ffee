// Wall-clock timing of phases and runs (progress lines, timing tables, the thread governor).
#pragma once
#include <chrono>

namespace cdem {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace cdem
