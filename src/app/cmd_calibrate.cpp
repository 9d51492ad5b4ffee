// cdem calibrate CASE.yaml -o DIR: the local parameters for the case's targets (docs/design.md "Command
// line", "Output files"): DIR/calibration.json, DIR/calibrated.yaml, DIR/report.md,
// DIR/elastic_fit.png, DIR/curves.png, and DIR/evaluations/ (every test, for --resume).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/commands.hpp"
#include "core/interrupt.hpp"
#include "app/input_context.hpp"
#include "app/run_case.hpp"
#include "calibration/calibrate.hpp"
#include "calibration/ensemble.hpp"
#include "calibration/evaluator.hpp"
#include "calibration/report.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "input/case.hpp"
#include "input/case_writer.hpp"
#include "io/plot.hpp"
#include "lab/specimen.hpp"

namespace cdem {

namespace {

struct CalibrateOptions {
  std::string file, out_dir;
  bool resume = false, quiet = false;
  CommonOptions common;
};

void write_outputs(const CalibrateOptions& o, const CalibrationRecord& r, const Evaluator& ev) {
  const std::string& dir = o.out_dir;
  write_file_atomically(dir + "/calibration.json", calibration_json(r).dump(2) + "\n");
  write_file_atomically(dir + "/report.md", calibration_markdown(r));
  const std::string header = fmt::format(
      "Written by cdem calibrate {} -o {}{}, on the packings of the seeds {} (their mean fitted).\n{}\nRun it: cdem run "
      "{}/calibrated.yaml -o OUT (on the first seed it reproduces that seed's tests; calibration.json's achieved values "
      "are the mean over the seeds, its sd their scatter).",
      o.file, dir, o.common.overrides.empty() ? "" : " with --set overrides", fmt::join(r.seeds, ", "),
      r.outcome.converged ? fmt::format("The stages run ({}) met their targets within tolerance.", fmt::join(r.c.calibration.stages, ", "))
                          : "NOT CONVERGED: " + r.outcome.stopped,
      dir);
  std::vector<std::string> tests = {"elastic"};  // those whose results `achieved` holds
  if (r.outcome.compression) tests.push_back("compression");
  if (r.outcome.tension) tests.push_back("tension");
  write_file_atomically(dir + "/calibrated.yaml",
                        case_with_material(o.file, o.common.overrides, r.outcome.material, tests, header));
  std::string message;
  const std::string scripts = std::filesystem::path(plot_curve_script()).parent_path().string();
  if (!r.outcome.identification.empty() &&
      !run_plot_script(scripts + "/plot_elastic_fit.py", {dir + "/calibration.json", dir + "/elastic_fit.png"},
                       dir + "/elastic_fit.png", message))
    fmt::print(stderr, "calibrate: warning: {}\n", message);
  // The final compression and tension curves: the evaluations of the final material.
  std::vector<std::pair<std::string, std::string>> curves;
  for (TestKind kind : {TestKind::compression, TestKind::tension})
    for (auto it = r.evaluations.rbegin(); it != r.evaluations.rend(); ++it)
      if (it->kind == kind && material_json(it->material) == material_json(r.outcome.material)) {
        curves.emplace_back(ev.curve_path(*it), to_string(kind));
        break;
      }
  if (!curves.empty() && !plot_curves(plot_curve_script(), dir + "/curves.png", curves, message))
    fmt::print(stderr, "calibrate: warning: {}\n", message);
}

void run_calibration(const CalibrateOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Case c = load_case(o.file, o.common.overrides);
  const CalibrationTargets targets = calibration_targets(c);
  ensure_directory(o.out_dir);
  if (!o.resume) std::filesystem::remove_all(o.out_dir + "/evaluations");  // a new calibration: no stale tests
  // One packing per seed; seeds that give the same packing (a packing file, the exact grid) add nothing.
  const std::vector<std::uint64_t> wanted = ensemble_seeds(c.specimen.seed, c.calibration.seeds);
  std::vector<SpecimenPacking> packings;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t seed : wanted) {
    Case cs = c;
    cs.specimen.seed = seed;
    SpecimenPacking p = with_case_context(c, o.common.overrides, [&] { return pack_specimen(cs); });
    if (!packings.empty() && same_spheres(p.packing, packings.front().packing)) {
      fmt::print(stderr, "calibrate: warning: seed {} packs the same spheres as seed {} (this specimen does not depend on "
                         "its seed: a packing file, or the exact grid with specimen.mesh_jitter = 0): calibrating on one "
                         "packing\n", seed, seeds.front());
      break;
    }
    packings.push_back(std::move(p));
    seeds.push_back(seed);
  }
  std::vector<std::size_t> sizes;
  for (const SpecimenPacking& p : packings) sizes.push_back(p.packing.size());
  fmt::print(stderr, "calibrate: {} of {} DEs (seed{} {}); stages {}; G_F target {:.4g} J/m2{}\n",
             packings.size() == 1 ? "specimen" : fmt::format("{} specimens", packings.size()), fmt::join(sizes, ", "),
             seeds.size() == 1 ? "" : "s", fmt::join(seeds, ", "), fmt::join(c.calibration.stages, ", "),
             targets.fracture_energy, targets.fracture_energy_estimated ? " (fib Model Code 2010 estimate from fc)" : "");
  // The evaluator adds each test's seed, kind and material to the identity of the case's tests.
  Evaluator ev(c, std::move(packings), seeds, o.out_dir, test_identity(o.file, o.common.overrides, c),
               c.calibration.max_runs, o.resume);
  CalibrationOutcome outcome;
  std::string failure;
  bool bad_input = false;
  try {
    outcome = calibrate(ev, targets, [&](const std::string& line) {
      if (!o.quiet) fmt::print(stderr, "{}\n", line);
    });
  } catch (const RunError& e) {
    outcome.stopped = e.what();
    failure = e.what();
  } catch (const InputError& e) {  // a target out of reach: the tests that showed it are kept
    outcome.stopped = e.what();
    failure = e.what();
    bad_input = true;
  }
  if (!failure.empty()) {
    outcome.material = ev.evaluations().empty() ? c.material : ev.evaluations().back().material;
    outcome.members = ev.members();  // the phase it stopped in
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The seeds whose mean the results are (the first seed alone when the first phase did not end).
  const std::vector<std::uint64_t> fitted_seeds(ev.seeds().begin(), ev.seeds().begin() + outcome.members);
  const CalibrationRecord record{c, targets, outcome, ev.evaluations(), wall, fitted_seeds};
  write_outputs(o, record, ev);
  fmt::print("{}", calibration_table(record));
  std::size_t tests = 0;
  for (const Evaluation& e : ev.evaluations()) tests += e.members.size();
  fmt::print("calibrate: {} parameter sets ({} tests, some shared) in {:.0f} s -> {}/calibration.json, calibrated.yaml, "
             "report.md\n", ev.evaluations().size(), tests, wall, o.out_dir);
  if (bad_input) throw InputError(failure);
  if (!failure.empty()) throw RunError(failure);
  if (!outcome.converged && outcome.finished)
    throw RunError(fmt::format("{}; the parameters reached are in {}/calibration.json and calibrated.yaml (loosen "
                               "calibration.tolerance, or calibrate again from calibrated.yaml)", outcome.stopped, o.out_dir));
  if (!outcome.converged)
    throw RunError(fmt::format("{}; the best point so far is in {}/calibration.json (continue with --resume after raising "
                               "calibration.max_runs)", outcome.stopped, o.out_dir));
}

}  // namespace

void add_calibrate_command(CLI::App& app, Ranks ranks) {
  auto opt = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand("calibrate", "Identify the local parameters (alpha, beta, gamma, E, nu of Eq. 2, "
                                                  "T, zeta, C0, eta) for the case's targets: writes DIR/calibration.json, "
                                                  "DIR/calibrated.yaml and DIR/report.md");
  cmd->add_option("CASE.yaml", opt->file, "Case file with a targets section (and optionally a calibration section)")
      ->required();
  cmd->add_option("-o,--output", opt->out_dir, "Output directory (created if needed)")->required();
  cmd->add_flag("--resume", opt->resume, "Reuse the tests already run in DIR/evaluations (the same parameters result)");
  cmd->add_flag("-q,--quiet", opt->quiet, "No line per test on stderr");
  add_common_options(*cmd, opt->common);
  cmd->callback([opt, ranks] {
    require_one_rank(ranks, "calibrate");
    apply_threads(opt->common);
    install_interrupt_handlers();  // a signal now checkpoints the running test (pack, law, bench: no work to save)
    run_calibration(*opt);
  });
}

}  // namespace cdem
