#include <omp.h>

#include <algorithm>
#include <thread>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/floating_point.hpp"

namespace cdem {

void add_common_options(CLI::App& cmd, CommonOptions& common) {
  cmd.add_option("--set", common.overrides, "Override a value of the input file, e.g. --set material.softening=6")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);  // one value per --set: a case file after it stays the case file
  cmd.add_option("--threads", common.threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores); "
                                              "results are bitwise the same for any number")
      ->check(CLI::NonNegativeNumber);
}

void apply_threads(const CommonOptions& common) {
  // More threads than this only oversubscribe the cores (20x slower measured at 10 000 on 2 cores),
  // and libgomp aborts when it cannot create them.
  const int hardware = std::max(1u, std::thread::hardware_concurrency());
  const int limit = 4 * hardware;
  if (common.threads > limit)
    throw InputError(fmt::format("--threads {}: expected at most {} (4 x the {} hardware threads of this machine)",
                                 common.threads, limit, hardware));
  if (common.threads > 0) omp_set_num_threads(common.threads);
  flush_subnormals_to_zero();  // a new thread count may start new threads
}

}  // namespace cdem

namespace cdem {

void require_one_rank(const Ranks& ranks, const char* command) {
  if (ranks && ranks->size() > 1)
    throw InputError(fmt::format("cdem {} runs on one MPI rank, and was started on {}: run it without mpirun (or "
                                 "with -n 1); `run` and `bench` share a simulation over several ranks",
                                 command, ranks->size()));
}

}  // namespace cdem
