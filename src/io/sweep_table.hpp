// The tables of a sweep: DIR/sweep.csv (SI units, full precision) and DIR/sweep.md (the same rows
// in GPa, MPa and 1e-3, for reading), one row per run and test.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/sweep_grid.hpp"

namespace cdem {

struct SweepRecord {
  std::string run;                  // the run's folder, relative to the sweep's
  std::vector<std::string> values;  // one per axis
  std::string test;                 // compression | tension | elastic; empty when the run failed
  double young_modulus = 0, poisson_ratio = 0, peak_stress = 0, peak_strain = 0;  // Pa, -, Pa, -
  std::optional<double> ductility_D05;  // compression
  std::uint64_t steps = 0;
  double wall_seconds = 0;
  bool quasi_static = true;
  std::string error;  // why the run failed; empty when it ran
};

// Header: run,<axis keys>,test,young_modulus,poisson_ratio,peak_stress,peak_strain,ductility_D05,
// steps,wall_seconds,quasi_static,error.
std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepRecord>& records);
std::string sweep_markdown(const std::vector<SweepAxis>& axes, const std::vector<SweepRecord>& records);

}  // namespace cdem
