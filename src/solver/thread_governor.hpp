// The number of OpenMP threads a Simulation's steps use, kept at the fastest count now. On a busy
// machine (another process holding a core, a laptop, a shared node), a step with more threads than
// free cores waits at each of its parallel loops for a thread the kernel has descheduled: 2 threads
// ran at 0.26x one thread's speed with one of 2 cores busy. The governor times the steps at the
// current count and, now and then, one epoch at a neighbouring count (one more or one fewer), and
// moves to the faster one.
// The results do not depend on the count (every parallel loop is per item, or an exact integer or
// max reduction), so it changes only the speed.
#pragma once
#include <array>
#include <cstdint>

namespace cdem {

class ThreadGovernor {
 public:
  // max_threads: the count asked for (--threads, OMP_NUM_THREADS); adaptive false keeps it.
  ThreadGovernor(int max_threads, bool adaptive);

  int threads() const { return current_; }  // for this step's parallel loops
  void step_took(double seconds);           // after each step

  int max_threads() const { return max_; }
  std::uint64_t changes() const { return changes_; }  // how often the count moved

 private:
  void end_epoch();
  double base_rate() const;  // the median of the recent base epochs: one stalled epoch does not decide

  int max_, current_, base_;  // base_: the count the epochs compare against
  bool adaptive_;
  // An epoch: at least kEpochSeconds of steps at one count (short enough to follow a load that
  // comes and goes, long enough to average the scheduler's noise).
  static constexpr double kEpochSeconds = 0.1;
  // A probe costs its epoch's speed when it loses: the interval between probes doubles after each
  // lost one (up to 64 epochs, 6.4 s: a wrong count is not kept longer) and starts again at 2 after a change.
  static constexpr int kFirstProbeInterval = 2, kLongestProbeInterval = 64;
  double epoch_seconds_ = 0;
  std::array<double, 5> recent_{};  // steps per second of the last base epochs, newest at recent_count_ - 1
  std::size_t recent_count_ = 0;
  std::uint64_t epoch_steps_ = 0, changes_ = 0;
  int epochs_since_probe_ = 0, probe_interval_ = kFirstProbeInterval, probe_direction_ = -1;
  bool probing_ = false;
};

}  // namespace cdem
