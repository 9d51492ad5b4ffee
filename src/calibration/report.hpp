// What `cdem calibrate` writes (docs/design.md "Output files"): calibration.json (parameters, achieved,
// targets, errors, every evaluation, wall time) and report.md (the paper's Tables 4, 5 and 6 for
// this concrete, side by side with the targets).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration/calibrate.hpp"

namespace cdem {

struct CalibrationRecord {
  const Case& c;
  const CalibrationTargets& targets;
  const CalibrationOutcome& outcome;
  const std::vector<Evaluation>& evaluations;
  double wall_seconds = 0;
  std::vector<std::uint64_t> seeds;  // of the packings whose mean was fitted
};

nlohmann::ordered_json calibration_json(const CalibrationRecord& r);
std::string calibration_markdown(const CalibrationRecord& r);

// The achieved values against the targets, one line each, for stdout.
std::string calibration_table(const CalibrationRecord& r);

}  // namespace cdem
