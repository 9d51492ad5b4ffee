// One function per command; each registers its sub-command and what it runs.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace cdem {

// Options every command accepts (docs/design.md "Command line").
struct CommonOptions {
  std::vector<std::string> overrides;  // --set key.path=value
  int threads = 0;                     // --threads N; 0: OpenMP's default
};

void add_common_options(CLI::App& cmd, CommonOptions& common);
void apply_threads(const CommonOptions& common);

void add_law_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_pack_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);

}  // namespace cdem
