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
#include "lab/test_runner.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {
namespace {


// A checkpoint or a finished test is only reused for the same case identity and test (bitwise
// continuation needs all of them).
std::uint64_t case_fingerprint(const RunRequest& o, const Case& c, TestKind kind) {
  return fingerprint_of(case_identity(o.file, o.overrides, c) + fmt::format("\ntest {}", to_string(kind)));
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
  const bool writes = !o.ranks || o.ranks->rank() == 0;  // and prints
  const bool quiet = o.quiet || !writes;
  ensure_directory(o.out_dir);
  if (writes) {
    remove_orphaned_temporaries(o.out_dir);
    // Until this run ends, the folder's summary would describe another run: it goes now.
    std::error_code ec;
    std::filesystem::remove(o.out_dir + "/summary.json", ec);
  }
  const auto t0 = Clock::now();
  // Every rank builds the same specimen (the packing is serial and deterministic).
  const SpecimenBuild b = with_case_context(c, o.overrides, [&] { return build_specimen(c); });
  const Assembly& a = b.assembly;
  if (writes) write_file_atomically(o.out_dir + "/packing.csv", packing_csv(a.spheres));
  if (!quiet)
    fmt::print(stderr, "specimen: {} DEs, {} links, Z = {:.3f} (interior {:.3f}), lambda = {:.4f}, compactness {:.4f} "
                       "({:.1f} s)\n", a.spheres.size(), a.links.size(), a.coordination, a.coordination_interior,
               a.lambda, a.compactness, seconds_since(t0));

  RunOutcome outcome;
  outcome.targets = c.targets;
  nlohmann::ordered_json& summary = outcome.summary;
  summary["case"] = o.file;
  summary["interaction_model"] = c.material.model;
  if (!o.resume && writes)  // every test's folder, also of a test this case does not run
    for (TestKind kind : {TestKind::compression, TestKind::tension, TestKind::elastic}) {
      const std::string dir = o.out_dir + "/" + to_string(kind);
      if (std::filesystem::is_directory(dir)) remove_test_outputs(dir);
    }
  if (o.ranks && o.ranks->size() > 1) {  // no rank looks into a folder before the first has cleared it
    double nothing[] = {0};
    o.ranks->max(nothing);
  }
  std::uint64_t steps_left = o.stop_after_steps;
  for (TestKind kind : kinds) {
    const std::string name = to_string(kind);
    ProgressReporter progress(name, c.output.progress_every_seconds, quiet);
    TestRunOptions t;
    t.dir = o.out_dir + "/" + name;
    t.fingerprint = case_fingerprint(o, c, kind);
    t.resume = o.resume;
    t.steps_left = o.stop_after_steps > 0 ? &steps_left : nullptr;
    t.ranks = o.ranks;
    t.on_row = [&](const UniaxialTest& test, const CurveRow& row) { progress.row(test, row); };
    t.on_end = [&](const TestResult& r, const PhaseTimes& phases, const RunTimer& timer) {
      if (writes) print_test_end(name, r, phases, timer, o.quiet);
    };
    TestRunOutcome run = run_test(t, c, a, kind);
    auto j = std::move(run.result);
    outcome.interrupted = run.stopped;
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
  if (writes) write_file_atomically(o.out_dir + "/summary.json", summary.dump(2) + "\n");
  return outcome;
}

}  // namespace cdem
