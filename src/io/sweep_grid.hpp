// The grid of a parameter sweep (`cdem sweep --vary key.path=v1,v2,...`): each --vary is one axis,
// and the runs are every combination of their values, the first axis varying slowest.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace cdem {

struct SweepAxis {
  std::string key;                  // a case key path, e.g. material.softening
  std::vector<std::string> values;  // YAML texts, each given to the case as --set key=value
};

// "key.path=v1,v2,...": values split at the commas outside brackets and quotes, so that
// specimen.size=[0.6,0.3,0.3],[0.4,0.4,0.4] is two values. Throws InputError naming the --vary for
// a missing '=', an empty key, an empty list or an empty value.
SweepAxis parse_vary(const std::string& text);

// Every combination of the axes' values (one string per axis), the first axis slowest. Throws
// InputError when two axes vary the same key.
std::vector<std::vector<std::string>> sweep_grid(const std::vector<SweepAxis>& axes);

// The overrides of one point: "key=value" per axis.
std::vector<std::string> sweep_overrides(const std::vector<SweepAxis>& axes, const std::vector<std::string>& point);

// The folder of run `index`: "003_softening=6_beta_r=5" (last key component = value, characters
// other than letters, digits and . - + = made '-').
std::string sweep_run_name(std::size_t index, const std::vector<SweepAxis>& axes, const std::vector<std::string>& point);

}  // namespace cdem
