#include "solver/thread_governor.hpp"

#include <algorithm>

namespace cdem {

ThreadGovernor::ThreadGovernor(int max_threads, bool adaptive)
    : max_(std::max(1, max_threads)), current_(max_), base_(max_), adaptive_(adaptive && max_ > 1) {}

void ThreadGovernor::step_took(double seconds) {
  if (!adaptive_) return;
  epoch_seconds_ += seconds;
  ++epoch_steps_;
  // A probe is a quarter epoch: on a busy machine the probed count is often the slow one.
  const double length = probing_ ? 0.25 * kEpochSeconds : kEpochSeconds;
  if (epoch_seconds_ >= length && epoch_steps_ >= 8) end_epoch();
}

void ThreadGovernor::end_epoch() {
  const double rate = static_cast<double>(epoch_steps_) / epoch_seconds_;
  epoch_seconds_ = 0;
  epoch_steps_ = 0;
  if (probing_) {
    probing_ = false;
    // A probe wins only clearly: scheduler noise must not make the count wander.
    if (rate > 1.1 * base_rate()) {
      base_ = current_;
      recent_[0] = rate;
      recent_count_ = 1;
      probe_interval_ = kFirstProbeInterval;
      ++changes_;
    } else {
      current_ = base_;
      probe_interval_ = std::min(2 * probe_interval_, kLongestProbeInterval);
    }
    return;
  }
  if (recent_count_ == recent_.size()) std::rotate(recent_.begin(), recent_.begin() + 1, recent_.end());
  recent_[std::min(recent_count_, recent_.size() - 1)] = rate;
  recent_count_ = std::min(recent_count_ + 1, recent_.size());
  if (++epochs_since_probe_ < probe_interval_) return;
  epochs_since_probe_ = 0;
  // Alternate down and up (down first: the busy machine is what the governor is for).
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int next = base_ + probe_direction_;
    probe_direction_ = -probe_direction_;
    if (next >= 1 && next <= max_) {
      current_ = next;
      probing_ = true;
      return;
    }
  }
}

double ThreadGovernor::base_rate() const {
  std::array<double, 5> r = recent_;
  const auto n = static_cast<std::ptrdiff_t>(recent_count_);
  std::nth_element(r.begin(), r.begin() + n / 2, r.begin() + n);
  return r[static_cast<std::size_t>(n / 2)];
}

}  // namespace cdem
