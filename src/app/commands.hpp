// One function per command; each registers its sub-command and what it runs.
#pragma once
#include <memory>

#include "core/communicator.hpp"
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

// The MPI ranks of this process's run (one without MPI, or outside mpirun): `run`, `sweep` and
// `bench` share their simulations over them; `pack` and `law` run on the first rank while the
// others wait; `calibrate` refuses more than one (require_one_rank).
using Ranks = std::shared_ptr<const Communicator>;
void require_one_rank(const Ranks& ranks, const char* command);

void add_law_command(CLI::App& app, Ranks ranks);
void add_bench_command(CLI::App& app, Ranks ranks);
void add_pack_command(CLI::App& app, Ranks ranks);
void add_run_command(CLI::App& app, Ranks ranks);
void add_sweep_command(CLI::App& app, Ranks ranks);
void add_calibrate_command(CLI::App& app, Ranks ranks);

}  // namespace cdem
