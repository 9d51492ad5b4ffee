// One case through the virtual lab, as `cdem run` does it: the specimen built once, then each test
// of test.type run (or resumed from its checkpoint, or kept when it finished earlier), and
// DIR/summary.json written. `cdem sweep` calls it once per point of its grid, so that a sweep's run
// gives the numbers of the same `cdem run`, bit for bit.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/communicator.hpp"
#include "input/case.hpp"

namespace cdem {

struct RunRequest {
  std::string file, out_dir;
  std::vector<std::string> overrides;  // --set key.path=value, in order
  bool resume = false, quiet = false;
  std::uint64_t stop_after_steps = 0;  // 0: run to the end
  // The MPI ranks that share each test (null: one). Every rank calls run_case alike; the first
  // writes the files and prints.
  std::shared_ptr<const Communicator> ranks;
};

struct RunOutcome {
  bool interrupted = false;       // stopped by stop_after_steps; a checkpoint holds the rest
  nlohmann::ordered_json summary;  // what DIR/summary.json holds (empty when interrupted)
  TargetsConfig targets;           // the case's, for the table of results
};

// Throws InputError for bad input, RunError when a run fails.
RunOutcome run_case(const RunRequest& request);

// What identifies a case's results: the program version, the case text, the --set overrides in
// order and the bytes of its specimen file, if any. Checkpoints, finished tests and calibration
// evaluations are only reused for the same identity.
std::string case_identity(const std::string& case_file, const std::vector<std::string>& overrides, const Case& c);

// The same without the sections that change no test's result (targets, calibration): the
// identity of a calibration's tests, so that raising calibration.max_runs or loosening a
// tolerance keeps them for --resume. Built from the parsed case with its overrides applied.
std::string test_identity(const std::string& case_file, const std::vector<std::string>& overrides, const Case& c);


}  // namespace cdem
