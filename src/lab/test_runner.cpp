#include "lab/test_runner.hpp"

#include <fmt/format.h>

#include <csignal>
#include <filesystem>
#include <optional>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/read_file.hpp"
#include "io/atomic_file.hpp"
#include "io/plot.hpp"
#include "lab/checkpoint.hpp"
#include "lab/test_outputs.hpp"

namespace cdem {
namespace {

// The outputs a test rewrites at each checkpoint and at its end.
void write_curves(const std::string& dir, const UniaxialTest& test) {
  write_file_atomically(dir + "/curve.csv", curve_csv(test.curve()));
  write_file_atomically(dir + "/monitor.csv", monitor_csv(test.curve()));
}

// A finished test's result.json, or nothing when it belongs to another case.
std::optional<nlohmann::ordered_json> finished_result(const std::string& path, std::uint64_t fingerprint) {
  nlohmann::ordered_json done;
  try {
    done = nlohmann::ordered_json::parse(read_file(path));
    if (done.value("fingerprint", std::string()) != fmt::format("{:016x}", fingerprint)) return std::nullopt;
    return done.at("result");
  } catch (const std::exception& e) {  // a JSON error, or the file could not be read (InputError)
    throw InputError(fmt::format("{}: unreadable result of a finished test ({}): delete it to run the test again, or "
                                 "rerun without --resume", path, e.what()));
  }
}

}  // namespace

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

TestRunOutcome run_test(const TestRunOptions& o, const LabCase& c, const Assembly& a, TestKind kind) {
  const std::string name = to_string(kind), dir = o.dir;
  const std::string result_path = dir + "/result.json", checkpoint_path = dir + "/checkpoint.bin";
  const std::uint64_t fingerprint = o.fingerprint;
  const bool writes = !o.ranks || o.ranks->rank() == 0;  // and prints
  ensure_directory(dir);
  // What the first rank sees in the folder decides for all (the ranks must take the same path).
  const auto seen = [&](const std::string& path) {
    double here[] = {writes && std::filesystem::exists(path) ? 1.0 : 0.0};
    if (o.ranks) o.ranks->max(here);
    return here[0] != 0;
  };
  const bool has_result = o.resume && seen(result_path), has_checkpoint = o.resume && seen(checkpoint_path);
  if (has_result) {
    if (auto done = finished_result(result_path, fingerprint)) {
      if (writes) fmt::print(stderr, "{}: finished in an earlier run, kept ({})\n", name, result_path);
      return {*done, false};
    }
  }

  UniaxialTest test(a, c, kind, o.ranks);
  double wall_before = 0;
  if (writes && o.resume && !has_checkpoint)
    fmt::print(stderr, "{}: --resume: nothing to resume (no {}): the test starts from the beginning\n", name,
               checkpoint_path);
  if (has_checkpoint) {
    const CheckpointContents saved = read_checkpoint(checkpoint_path, test.simulation(), fingerprint);
    const auto state = nlohmann::json::parse(saved.lab_state);
    test.restore_lab_state(state.at("test"));
    wall_before = state.at("wall_seconds");
    if (writes)
      fmt::print(stderr, "{}: resumed from {} at step {} (strain {:.4g})\n", name, checkpoint_path,
               test.simulation().steps(), test.platen_strain());
  }

  RunTimer timer;
  UniaxialTest::Hooks hooks;
  if (o.on_row) hooks.row = o.on_row;
  hooks.snapshot = [&](UniaxialTest& t, double) {
    const auto t0 = Clock::now();
    write_snapshot(dir, t);
    timer.output += seconds_since(t0);
  };
  auto checkpoint = [&] {
    const auto t0 = Clock::now();
    if (writes) write_curves(dir, test);
    const nlohmann::json state = {{"test", test.lab_state()}, {"wall_seconds", wall_before + timer.total()}};
    write_checkpoint(checkpoint_path, test.simulation(), state.dump(), fingerprint);
    timer.checkpoint += seconds_since(t0);
  };

  const double every = c.output.checkpoint_every_seconds;
  auto last_checkpoint = Clock::now();
  constexpr std::uint64_t chunk = 200;  // steps between two looks at the clock
  while (true) {
    if (o.steps_left != nullptr && *o.steps_left == 0) {
      checkpoint();
      if (writes)
        fmt::print(stderr, "{}: stopped after the requested steps at step {}; checkpoint {} (continue with --resume)\n",
                 name, test.simulation().steps(), checkpoint_path);
      return {{}, true};
    }
    const std::uint64_t n = o.steps_left != nullptr ? std::min(chunk, *o.steps_left) : chunk;
    const std::uint64_t before = test.simulation().steps();
    const bool finished = test.advance(n, hooks);
    if (o.steps_left != nullptr) *o.steps_left -= std::min(*o.steps_left, test.simulation().steps() - before);
    if (finished) break;
    int sig = interrupt_signal();
    bool due = every > 0 && seconds_since(last_checkpoint) >= every;
    if (o.ranks && o.ranks->size() > 1) {  // the ranks checkpoint together, or not at all
      double flags[] = {static_cast<double>(sig), due ? 1.0 : 0.0};
      o.ranks->max(flags);
      sig = static_cast<int>(flags[0]);
      due = flags[1] != 0;
    }
    if (sig != 0) {
      checkpoint();
      throw Interrupted(sig, fmt::format("{}: interrupted by {} at step {}; checkpoint {} (continue with the same "
                                         "command and --resume)",
                                         name, sig == SIGINT ? "SIGINT" : "SIGTERM", test.simulation().steps(),
                                         checkpoint_path));
    }
    if (due) {
      checkpoint();
      last_checkpoint = Clock::now();
    }
  }

  auto t0 = Clock::now();
  std::string message;
  if (writes) {
    write_curves(dir, test);
    const std::string script = plot_curve_script();
    if (!plot_curves(script, dir + "/curve.png", {{dir + "/curve.csv", name}}, message))
      fmt::print(stderr, "{}: warning: {}\n", name, message);
  }
  timer.output += seconds_since(t0);
  const TestResult r = test.result();
  auto j = result_json(r, wall_before + timer.total());
  if (writes) {
    write_file_atomically(result_path,
                          nlohmann::ordered_json{{"fingerprint", fmt::format("{:016x}", fingerprint)}, {"result", j}}
                                  .dump(2) + "\n");
    std::filesystem::remove(checkpoint_path);
  }
  if (o.on_end) o.on_end(r, test.simulation().phase_times(), timer);
  return {j, false};
}


}  // namespace cdem
