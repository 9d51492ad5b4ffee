// cdem run CASE.yaml -o DIR: the virtual tests of a case (docs/design.md "Command line", "Output files").
#include <fmt/format.h>

#include <memory>

#include "app/commands.hpp"
#include "core/interrupt.hpp"
#include "app/run_case.hpp"
#include "app/run_report.hpp"

namespace cdem {

void add_run_command(CLI::App& app, Ranks ranks) {
  struct Options {
    RunRequest request;
    CommonOptions common;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("run", "Run the virtual test(s) of the case (uniaxial compression, tension, "
                                            "elastic): writes DIR/summary.json and, per test, curve.csv, "
                                            "monitor.csv, curve.png and a damage.pvd series");
  cmd->add_option("CASE.yaml", opt->request.file, "Case file")->required();
  cmd->add_option("-o,--output", opt->request.out_dir, "Output directory (created if needed)")->required();
  cmd->add_flag("--resume", opt->request.resume, "Continue from DIR's checkpoints; tests already finished are kept");
  cmd->add_option("--stop-after-steps", opt->request.stop_after_steps,
                  "Write a checkpoint and stop after this many solver steps (for batch time limits); 0: never")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("-q,--quiet", opt->request.quiet, "No progress lines or timing tables on stderr");
  add_common_options(*cmd, opt->common);
  cmd->callback([opt, ranks] {
    apply_threads(opt->common);
    install_interrupt_handlers();  // a signal now checkpoints the running test (pack, law, bench: no work to save)
    RunRequest request = opt->request;
    request.overrides = opt->common.overrides;
    request.ranks = ranks;
    const RunOutcome outcome = run_case(request);
    if (outcome.interrupted || ranks->rank() != 0) return;
    print_summary_table(outcome.summary, outcome.targets);
    fmt::print("run: -> {}/summary.json\n", request.out_dir);
  });
}

}  // namespace cdem
