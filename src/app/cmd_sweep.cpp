// cdem sweep CASE.yaml -o DIR --vary key.path=v1,v2,... [--vary ...]: one `cdem run` per point of
// the grid of the varied values, each into its own folder, then DIR/sweep.csv, DIR/sweep.md and one
// overlay of the stress-strain curves per test (docs/design.md "Command line", "Output files").
#include <fmt/format.h>

#include <chrono>
#include <map>
#include <memory>

#include "core/clock.hpp"
#include "app/commands.hpp"
#include "app/run_case.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "input/case.hpp"
#include "io/plot.hpp"
#include "io/sweep_grid.hpp"
#include "io/sweep_table.hpp"

namespace cdem {

namespace {


struct SweepOptions {
  RunRequest base;
  std::vector<std::string> vary;
  CommonOptions common;
};

// The rows of one finished run: one per test of its summary, in the order the tests ran.
std::vector<SweepRecord> records_of(const std::string& run, const std::vector<std::string>& values,
                                    const nlohmann::ordered_json& summary) {
  std::vector<SweepRecord> out;
  for (const char* test : {"elastic", "compression", "tension"}) {
    if (!summary.contains(test)) continue;
    const auto& t = summary[test];
    SweepRecord r;
    r.run = run;
    r.values = values;
    r.test = test;
    r.young_modulus = t.value("young_modulus", 0.0);
    r.poisson_ratio = t.value("poisson_ratio", 0.0);
    r.peak_stress = t.value("peak_stress", 0.0);
    r.peak_strain = t.value("peak_strain", 0.0);
    if (t.contains("ductility_D05") && t["ductility_D05"].is_number()) r.ductility_D05 = t["ductility_D05"].get<double>();
    r.steps = t.value("steps", std::uint64_t{0});
    r.wall_seconds = t.value("wall_seconds", 0.0);
    r.quasi_static = t["quasi_static"].value("ok", true);
    out.push_back(std::move(r));
  }
  return out;
}

std::string short_result(const SweepRecord& r) {
  std::string s = fmt::format("{} E {:.4g} GPa, nu {:.3f}, peak {:.4g} MPa", r.test, r.young_modulus * 1e-9,
                              r.poisson_ratio, r.peak_stress * 1e-6);
  if (r.ductility_D05) s += fmt::format(", D0.5 {:.3g}e-3", *r.ductility_D05 * 1e3);
  return s;
}

// DIR/<test>_curves.png: every run's curve of that test, the values and results in the legend.
void plot_overlays(const std::string& dir, const std::vector<SweepAxis>& axes, const std::vector<SweepRecord>& records) {
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> by_test;
  for (const SweepRecord& r : records) {
    if (!r.error.empty()) continue;
    std::string label;
    for (std::size_t k = 0; k < axes.size(); ++k) label += fmt::format("{}{}={}", k ? ", " : "", axes[k].key, r.values[k]);
    label += fmt::format(": E {:.3g} GPa, peak {:.3g} MPa", r.young_modulus * 1e-9, r.peak_stress * 1e-6);
    if (r.ductility_D05) label += fmt::format(", D0.5 {:.3g}e-3", *r.ductility_D05 * 1e3);
    by_test[r.test].emplace_back(fmt::format("{}/{}/{}/curve.csv", dir, r.run, r.test), label);
  }
  std::string keys;
  for (const SweepAxis& a : axes) keys += fmt::format("{}{}", keys.empty() ? "" : " x ", a.key);
  for (const auto& [test, curves] : by_test) {
    std::string message;
    const std::string png = fmt::format("{}/{}_curves.png", dir, test);
    if (!plot_curves(plot_curve_script(), png, curves, message, {"--overlay", "--title", fmt::format("{}: {}", test, keys)}))
      fmt::print(stderr, "sweep: warning: {}\n", message);
  }
}

// ranks: every rank runs the sweep alike, each run shared over them; the first writes and prints.
void run_sweep(const SweepOptions& o, const Ranks& ranks) {
  const bool writes = ranks->rank() == 0;
  std::vector<SweepAxis> axes;
  for (const std::string& v : o.vary) axes.push_back(parse_vary(v));
  const auto grid = sweep_grid(axes);
  // Every point is checked before the first run: a bad value stops the sweep before any work.
  for (const auto& point : grid) {
    std::vector<std::string> overrides = o.common.overrides;
    for (const std::string& s : sweep_overrides(axes, point)) overrides.push_back(s);
    try {
      (void)load_case(o.base.file, overrides);
    } catch (const InputError& e) {
      std::string what = e.what();
      for (const SweepAxis& a : axes)  // a message about a varied key names the --vary, not a --set
        if (what.rfind("--set " + a.key + ":", 0) == 0) what.replace(0, 6, "--vary ");
      throw InputError(what);
    }
  }
  ensure_directory(o.base.out_dir);
  std::vector<SweepRecord> records;
  bool failed = false, bad_input = false;
  const auto t0 = Clock::now();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::string name = sweep_run_name(i, axes, grid[i]);
    RunRequest request = o.base;
    request.ranks = ranks;
    request.out_dir = o.base.out_dir + "/" + name;
    request.overrides = o.common.overrides;
    for (const std::string& s : sweep_overrides(axes, grid[i])) request.overrides.push_back(s);
    std::string what;
    for (std::size_t k = 0; k < axes.size(); ++k) what += fmt::format("{}{}", k ? " " : "", sweep_overrides(axes, grid[i])[k]);
    if (writes) fmt::print(stderr, "sweep: run {}/{} ({}) -> {}\n", i + 1, grid.size(), what, request.out_dir);
    const auto start = Clock::now();
    try {
      const RunOutcome outcome = run_case(request);
      const auto rows = records_of(name, grid[i], outcome.summary);
      std::string line;
      for (const SweepRecord& r : rows) line += fmt::format("{}{}", line.empty() ? "" : "; ", short_result(r));
      if (writes)
        fmt::print(stderr, "sweep: run {}/{} done in {:.1f} s: {}\n", i + 1, grid.size(), seconds_since(start), line);
      records.insert(records.end(), rows.begin(), rows.end());
    } catch (const Interrupted&) {
      throw;  // the run wrote its checkpoint: the sweep stops there, --resume goes on
    } catch (const std::exception& e) {
      // On several ranks a failure may be one rank's alone (a file the first could not write): the
      // ranks cannot agree to go on, so the program stops (main stops every rank).
      if (ranks->size() > 1) throw;  // RunError, or an InputError only the specimen shows (an unreachable Z)
      failed = true;
      bad_input = bad_input || dynamic_cast<const InputError*>(&e) != nullptr;
      if (writes) fmt::print(stderr, "sweep: run {}/{} failed: {}\n", i + 1, grid.size(), e.what());
      SweepRecord r;
      r.run = name;
      r.values = grid[i];
      r.error = e.what();
      records.push_back(std::move(r));
    }
    if (writes) {
      write_file_atomically(o.base.out_dir + "/sweep.csv", sweep_csv(axes, records));
      write_file_atomically(o.base.out_dir + "/sweep.md", sweep_markdown(axes, records));
    }
  }
  if (writes) {
    plot_overlays(o.base.out_dir, axes, records);
    fmt::print("sweep: {} runs in {:.1f} s -> {}/sweep.csv, sweep.md, <test>_curves.png\n", grid.size(),
               seconds_since(t0), o.base.out_dir);
  }
  if (bad_input) throw InputError("some runs of the sweep had bad input (sweep.csv says which and why)");
  if (failed) throw RunError("some runs of the sweep failed (sweep.csv says which and why)");
}

}  // namespace

void add_sweep_command(CLI::App& app, Ranks ranks) {
  auto opt = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run the case once per combination of the --vary values, each into "
                                              "DIR/<NNN_key=value>/ as `cdem run` would; writes DIR/sweep.csv, "
                                              "DIR/sweep.md and DIR/<test>_curves.png");
  cmd->add_option("CASE.yaml", opt->base.file, "Case file")->required();
  cmd->add_option("-o,--output", opt->base.out_dir, "Output directory (created if needed)")->required();
  cmd->add_option("--vary", opt->vary, "A key and its values, e.g. --vary material.softening=3,6,13 (repeat for a "
                                       "grid; lists in brackets, e.g. specimen.size=[0.6,0.3,0.3],[0.4,0.4,0.4])")
      ->type_name("KEY.PATH=V1,V2,...")
      ->required()
      ->take_all();
  cmd->add_flag("--resume", opt->base.resume, "Keep the runs and tests already finished in DIR; continue the others");
  cmd->add_flag("-q,--quiet", opt->base.quiet, "Only the sweep's own lines on stderr (no progress of each run)");
  add_common_options(*cmd, opt->common);
  cmd->callback([opt, ranks] {
    apply_threads(opt->common);
    install_interrupt_handlers();  // a signal now checkpoints the running test (pack, law, bench: no work to save)
    run_sweep(*opt, ranks);
  });
}

}  // namespace cdem
