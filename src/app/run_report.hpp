// What `cdem run` prints: progress lines on stderr during a test, the timing table per phase at its
// end (as LAMMPS prints), and the table of results against the case's targets.
#pragma once
#include <chrono>
#include <string>

#include <nlohmann/json.hpp>

#include "input/case.hpp"
#include "lab/test_runner.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {

class ProgressReporter {
 public:
  ProgressReporter(std::string name, double every_seconds, bool quiet);
  void row(const UniaxialTest& test, const CurveRow& row);

 private:
  std::string name_;
  double every_;
  bool quiet_;
  std::chrono::steady_clock::time_point last_;
  std::uint64_t last_steps_ = 0;
  double last_communication_ = 0;  // MPI seconds at the last line
  bool first_ = true;
};

void print_test_end(const std::string& name, const TestResult& r, const PhaseTimes& solver, const RunTimer& timer,
                    bool quiet);

// E, nu, fc, ft, D0.5 of the summary against the targets given (stdout).
void print_summary_table(const nlohmann::ordered_json& summary, const TargetsConfig& targets);

}  // namespace cdem
