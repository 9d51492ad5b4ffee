// One virtual test run to its end in its own folder, as `cdem run`, `cdem sweep` and a calibration
// need it: a finished test of the same identity kept, a checkpoint resumed, checkpoints written on a
// wall-clock interval, on a signal and after a budget of steps, and the test's files written
// (curve.csv, monitor.csv, curve.png, the damage snapshots, result.json).
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "assembly/assembly.hpp"
#include "core/clock.hpp"
#include "lab/test_config.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {

// Seconds since the test (re)started, and those spent writing files.
struct RunTimer {
  Clock::time_point start = Clock::now();
  double output = 0, checkpoint = 0;
  double total() const { return seconds_since(start); }
};

struct TestRunOptions {
  std::string dir;               // the test's folder (created)
  std::uint64_t fingerprint = 0;  // of the case and test: a checkpoint or result of another is not reused
  bool resume = false;
  std::uint64_t* steps_left = nullptr;  // when given: stop with a checkpoint once that many steps are taken
  std::function<void(const UniaxialTest&, const CurveRow&)> on_row;  // after each curve row (progress)
  // At the end of a test that ran (not of one kept): its result, solver phases and timer.
  std::function<void(const TestResult&, const PhaseTimes&, const RunTimer&)> on_end;
  // The MPI ranks that share the test (null: one). Every rank calls run_test; the first writes the files.
  std::shared_ptr<const Communicator> ranks;
};

struct TestRunOutcome {
  nlohmann::ordered_json result;  // what result.json holds under "result" (empty when stopped)
  bool stopped = false;           // by steps_left: the checkpoint holds the rest
};

// Throws Interrupted on SIGINT/SIGTERM after writing the checkpoint; InputError for an unreadable
// result or checkpoint; RunError when the test fails.
TestRunOutcome run_test(const TestRunOptions& o, const LabCase& c, const Assembly& a, TestKind kind);

// Removes the files run_test writes into `dir` (other files are left), so that a new run there
// leaves none of an earlier one's.
void remove_test_outputs(const std::string& dir);

}  // namespace cdem
