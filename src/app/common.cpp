#include <omp.h>

#include "app/commands.hpp"
#include "core/floating_point.hpp"

namespace cdem {

void add_common_options(CLI::App& cmd, CommonOptions& common) {
  cmd.add_option("--set", common.overrides, "Override a value of the input file, e.g. --set material.softening=6")
      ->type_name("KEY.PATH=VALUE")
      ->take_all();
  cmd.add_option("--threads", common.threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores); "
                                              "results are bitwise the same for any number")
      ->check(CLI::NonNegativeNumber);
}

void apply_threads(const CommonOptions& common) {
  if (common.threads > 0) omp_set_num_threads(common.threads);
  flush_subnormals_to_zero();  // a new thread count may start new threads
}

}  // namespace cdem
