#include "app/run_case.hpp"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/input_context.hpp"
#include "app/run_report.hpp"
#include "core/clock.hpp"
#include "core/read_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "input/case.hpp"
#include "io/packing_csv.hpp"
#include "io/plot.hpp"
#include "input/yaml_schema.hpp"
#include "lab/checkpoint.hpp"
#include "lab/specimen.hpp"
#include "lab/test_outputs.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {
namespace {


// A checkpoint or a finished test is only reused for the same case identity and test (bitwise
// continuation needs all of them).
std::uint64_t case_fingerprint(const RunRequest& o, const Case& c, TestKind kind) {
  return fingerprint_of(case_identity(o.file, o.overrides, c) + fmt::format("\ntest {}", to_string(kind)));
}

// The outputs a test rewrites at each checkpoint and at its end.
void write_curves(const std::string& dir, const UniaxialTest& test) {
  write_file_atomically(dir + "/curve.csv", curve_csv(test.curve()));
  write_file_atomically(dir + "/monitor.csv", monitor_csv(test.curve()));
}

// The files a test writes into its folder, so that a new run there leaves none of an earlier one's.
void remove_test_outputs(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string n = it->path().filename().string();
    const bool snapshot = n.rfind("damage_", 0) == 0 && n.size() > 4 && n.compare(n.size() - 4, 4, ".vtu") == 0;
    if (snapshot || n == "damage.pvd" || n == "curve.csv" || n == "monitor.csv" || n == "curve.png" ||
        n == "result.json" || n == "checkpoint.bin") {
      std::error_code rm;
      fs::remove(it->path(), rm);
    }
  }
}

// A finished test's result.json, or nothing when it belongs to another case.
std::optional<nlohmann::ordered_json> finished_result(const std::string& path, std::uint64_t fingerprint) {
  nlohmann::ordered_json done;
  try {
    done = nlohmann::ordered_json::parse(read_file(path));
    if (done.value("fingerprint", std::string()) != fmt::format("{:016x}", fingerprint)) return std::nullopt;
    return done.at("result");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: unreadable result of a finished test ({}): delete it to run the test again, or "
                                 "rerun without --resume", path, e.what()));
  }
}

// Runs (or resumes, or reuses) one test; returns its summary object.
nlohmann::ordered_json run_test(const RunRequest& o, const Case& c, const Assembly& a, TestKind kind,
                                std::uint64_t& steps_left, bool& interrupted) {
  const std::string name = to_string(kind), dir = o.out_dir + "/" + name;
  const std::string result_path = dir + "/result.json", checkpoint_path = dir + "/checkpoint.bin";
  const std::uint64_t fingerprint = case_fingerprint(o, c, kind);
  ensure_directory(dir);
  if (o.resume && std::filesystem::exists(result_path)) {
    if (auto done = finished_result(result_path, fingerprint)) {
      fmt::print(stderr, "{}: finished in an earlier run, kept ({})\n", name, result_path);
      return *done;
    }
  }

  UniaxialTest test(a, c, kind);
  double wall_before = 0;
  if (o.resume && !std::filesystem::exists(checkpoint_path))
    fmt::print(stderr, "{}: --resume: nothing to resume (no {}): the test starts from the beginning\n", name,
               checkpoint_path);
  if (o.resume && std::filesystem::exists(checkpoint_path)) {
    const CheckpointContents saved = read_checkpoint(checkpoint_path, test.simulation(), fingerprint);
    const auto state = nlohmann::json::parse(saved.lab_state);
    test.restore_lab_state(state.at("test"));
    wall_before = state.at("wall_seconds");
    fmt::print(stderr, "{}: resumed from {} at step {} (strain {:.4g})\n", name, checkpoint_path,
               test.simulation().steps(), test.platen_strain());
  }

  RunTimer timer;
  ProgressReporter progress(name, c.output.progress_every_seconds, o.quiet);
  UniaxialTest::Hooks hooks;
  hooks.row = [&](const UniaxialTest& t, const CurveRow& row) { progress.row(t, row); };
  hooks.snapshot = [&](UniaxialTest& t, double) {
    const auto t0 = Clock::now();
    write_snapshot(dir, t);
    timer.output += seconds_since(t0);
  };
  auto checkpoint = [&] {
    const auto t0 = Clock::now();
    write_curves(dir, test);
    const nlohmann::json state = {{"test", test.lab_state()}, {"wall_seconds", wall_before + timer.total()}};
    write_checkpoint(checkpoint_path, test.simulation(), state.dump(), fingerprint);
    timer.checkpoint += seconds_since(t0);
  };

  const double every = c.output.checkpoint_every_seconds;
  auto last_checkpoint = Clock::now();
  constexpr std::uint64_t chunk = 200;  // steps between two looks at the clock
  while (true) {
    if (o.stop_after_steps > 0 && steps_left == 0) {
      checkpoint();
      fmt::print(stderr, "{}: stopped after the requested steps at step {}; checkpoint {} (continue with --resume)\n",
                 name, test.simulation().steps(), checkpoint_path);
      interrupted = true;
      return {};
    }
    const std::uint64_t n = o.stop_after_steps > 0 ? std::min(chunk, steps_left) : chunk;
    const std::uint64_t before = test.simulation().steps();
    const bool finished = test.advance(n, hooks);
    if (o.stop_after_steps > 0) steps_left -= std::min(steps_left, test.simulation().steps() - before);
    if (finished) break;
    if (const int sig = interrupt_signal()) {
      checkpoint();
      throw Interrupted(sig, fmt::format("{}: interrupted by {} at step {}; checkpoint {} (continue with the same "
                                         "command and --resume)",
                                         name, sig == SIGINT ? "SIGINT" : "SIGTERM", test.simulation().steps(),
                                         checkpoint_path));
    }
    if (every > 0 && seconds_since(last_checkpoint) >= every) {
      checkpoint();
      last_checkpoint = Clock::now();
    }
  }

  auto t0 = Clock::now();
  write_curves(dir, test);
  std::string message;
  const std::string script = plot_curve_script();
  if (!plot_curves(script, dir + "/curve.png", {{dir + "/curve.csv", name}}, message))
    fmt::print(stderr, "{}: warning: {}\n", name, message);
  timer.output += seconds_since(t0);
  const TestResult r = test.result();
  auto j = result_json(r, wall_before + timer.total());
  write_file_atomically(result_path,
                        nlohmann::ordered_json{{"fingerprint", fmt::format("{:016x}", fingerprint)}, {"result", j}}
                                .dump(2) + "\n");
  std::filesystem::remove(checkpoint_path);
  print_test_end(name, r, test.simulation().phase_times(), timer, o.quiet);
  return j;
}

}  // namespace

std::string case_identity(const std::string& case_file, const std::vector<std::string>& overrides, const Case& c) {
  std::string text = "cdem " CDEM_VERSION "\n";
  text += read_file(case_file);
  for (const auto& s : overrides) text.append("\n--set ").append(s);
  if (!c.specimen.file.empty()) text.append("\n").append(read_file(c.specimen.file));
  return text;
}

std::string test_identity(const std::string& case_file, const std::vector<std::string>& overrides, const Case& c) {
  const yaml::Document doc(case_file, "case", overrides);
  YAML::Node tree = YAML::Clone(doc.tree());
  tree.remove("targets");
  tree.remove("calibration");
  YAML::Emitter out;
  out << tree;
  std::string text = "cdem " CDEM_VERSION "\n";
  text += out.c_str();
  if (!c.specimen.file.empty()) text.append("\n").append(read_file(c.specimen.file));
  return text;
}

RunOutcome run_case(const RunRequest& o) {
  const Case c = load_case(o.file, o.overrides);
  std::vector<TestKind> kinds;
  for (const auto& t : c.test.types) kinds.push_back(test_kind(t));
  ensure_directory(o.out_dir);
  remove_orphaned_temporaries(o.out_dir);
  // Until this run ends, the folder's summary would describe another run: it goes now.
  std::error_code ec;
  std::filesystem::remove(o.out_dir + "/summary.json", ec);
  const auto t0 = Clock::now();
  const SpecimenBuild b = with_case_context(c, o.overrides, [&] { return build_specimen(c); });
  const Assembly& a = b.assembly;
  write_file_atomically(o.out_dir + "/packing.csv", packing_csv(a.spheres));
  if (!o.quiet)
    fmt::print(stderr, "specimen: {} DEs, {} links, Z = {:.3f} (interior {:.3f}), lambda = {:.4f}, compactness {:.4f} "
                       "({:.1f} s)\n", a.spheres.size(), a.links.size(), a.coordination, a.coordination_interior,
               a.lambda, a.compactness, seconds_since(t0));

  RunOutcome outcome;
  outcome.targets = c.targets;
  nlohmann::ordered_json& summary = outcome.summary;
  summary["case"] = o.file;
  summary["interaction_model"] = c.material.model;
  if (!o.resume)  // every test's folder, also of a test this case does not run
    for (TestKind kind : {TestKind::compression, TestKind::tension, TestKind::elastic}) {
      const std::string dir = o.out_dir + "/" + to_string(kind);
      if (std::filesystem::is_directory(dir)) remove_test_outputs(dir);
    }
  std::uint64_t steps_left = o.stop_after_steps;
  for (TestKind kind : kinds) {
    auto j = run_test(o, c, a, kind, steps_left, outcome.interrupted);
    if (outcome.interrupted) {
      summary = nlohmann::ordered_json();
      return outcome;
    }
    summary[to_string(kind)] = std::move(j);
  }
  summary["specimen"] = specimen_json(b);
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();
  for (TestKind kind : kinds) {
    const auto& q = summary[to_string(kind)]["quasi_static"];
    if (q.contains("warning")) warnings.push_back(fmt::format("{}: {}", to_string(kind), q["warning"].get<std::string>()));
  }
  summary["warnings"] = warnings;
  write_file_atomically(o.out_dir + "/summary.json", summary.dump(2) + "\n");
  return outcome;
}

}  // namespace cdem
