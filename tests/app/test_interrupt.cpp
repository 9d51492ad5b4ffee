// Signals and reused output folders (README "Reliability"): SIGINT and SIGTERM stop a run with a
// checkpoint, exit 130 and 143 and say how to resume; the resumed run ends with the curve of an
// uninterrupted one. A new run in an old folder leaves nothing of the old run behind.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include <gtest/gtest.h>

#include "app/cli_runner.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::TempDir;

// A few hundred DEs pulled slowly enough (about 1 s in Release) to be interrupted on the way.
const char* slow_case = R"(specimen:
  shape: box
  size: [0.12, 0.06, 0.06]
  element_size: 0.04
  platen_thickness: 0.012
material: {young_modulus: 30e9, poisson_ratio: 0.2, tension_cutoff: 3.65e6, cohesion: 14e6, softening: 3}
test:
  type: tension
  strain_rate: 0.1
  stop: {post_peak_stress_ratio: 0.5, max_strain: 0.004}
output: {vtk_every_strain: 2.0e-5, progress_every_seconds: 0}
)";

struct Started {
  pid_t pid;
};

// Starts `cdem ARGS` in `dir` (stdout and stderr to cdem.stdout, cdem.stderr).
Started start_cdem(const fs::path& dir, const std::string& args) {
  const std::string cmd = "cd " + quote(dir.string()) + " && exec " + quote(CDEM_BINARY) + " " + args +
                          " >cdem.stdout 2>cdem.stderr";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return {pid};
}

// Waits for `file` to appear (the run is under way), then sends `sig`; returns the exit status.
int interrupt_when(const Started& s, const fs::path& file, int sig) {
  for (int i = 0; i < 600 && !fs::exists(file); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  kill(s.pid, sig);
  int raw = 0;
  waitpid(s.pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(Interrupt, SignalsCheckpointAndTheResumedRunEndsWithTheUninterruptedCurve) {
  TempDir dir;
  std::ofstream(dir.path() / "slow.yaml") << slow_case;
  const CliRun whole = run_cdem(dir.path(), "run slow.yaml -o whole -q");
  ASSERT_EQ(whole.status, 0) << describe(whole);

  const int first = interrupt_when(start_cdem(dir.path(), "run slow.yaml -o parts -q"),
                                   dir.path() / "parts/tension/damage_0001.vtu", SIGINT);
  const std::string err = read_text(dir.path() / "cdem.stderr");
  ASSERT_EQ(first, 130) << err;
  EXPECT_NE(err.find("interrupted by SIGINT"), std::string::npos) << err;
  EXPECT_NE(err.find("--resume"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir.path() / "parts/tension/checkpoint.bin"));
  EXPECT_FALSE(fs::exists(dir.path() / "parts/summary.json"));

  int snapshots = 0;  // the resumed run goes on numbering them: the next one shows it under way
  for (const auto& e : fs::directory_iterator(dir.path() / "parts/tension"))
    snapshots += e.path().extension() == ".vtu" ? 1 : 0;
  char next[32];
  std::snprintf(next, sizeof next, "damage_%04d.vtu", snapshots);
  const int second = interrupt_when(start_cdem(dir.path(), "run slow.yaml -o parts -q --resume"),
                                    dir.path() / "parts/tension" / next, SIGTERM);
  const std::string err2 = read_text(dir.path() / "cdem.stderr");
  ASSERT_EQ(second, 143) << err2;
  EXPECT_NE(err2.find("resumed from"), std::string::npos) << err2;
  EXPECT_NE(err2.find("interrupted by SIGTERM"), std::string::npos) << err2;

  const CliRun last = run_cdem(dir.path(), "run slow.yaml -o parts -q --resume");
  ASSERT_EQ(last.status, 0) << describe(last);
  EXPECT_EQ(read_text(dir.path() / "parts/tension/curve.csv"), read_text(dir.path() / "whole/tension/curve.csv"));
}

TEST(Interrupt, ResumeWithNothingToResumeSaysSo) {
  TempDir dir;
  std::ofstream(dir.path() / "slow.yaml") << slow_case;
  const CliRun r = run_cdem(dir.path(), "run slow.yaml -o fresh -q --resume --stop-after-steps 10");
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_NE(r.err.find("tension: --resume: nothing to resume"), std::string::npos) << r.err;
}

TEST(Interrupt, ANewRunInAReusedFolderLeavesNothingOfTheOldOne) {
  TempDir dir;
  std::ofstream(dir.path() / "slow.yaml") << slow_case;
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(run_cdem(dir.path(), "run slow.yaml -o out -q --set test.strain_rate=0.5").status, 0);
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  ASSERT_TRUE(fs::exists(out / "tension/damage_0003.vtu"));
  // Debris of an interrupted write by a process that is gone (pid 2^22 + 1 is above Linux's pid_max
  // default of 2^22), and one of this test's own process that is still alive.
  std::ofstream(out / "summary.json.tmp.4194305") << "{";
  std::ofstream(out / "tension/curve.csv.tmp.4194305") << "x";
  const std::string alive = "summary.json.tmp." + std::to_string(getpid());
  std::ofstream(out / alive) << "{";

  // A new run of another test, stopped early: neither the old summary nor the old tension test stays.
  const CliRun r = run_cdem(dir.path(), "run slow.yaml -o out -q --set test.type=compression --stop-after-steps 20");
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "tension/result.json"));
  EXPECT_FALSE(fs::exists(out / "tension/damage_0003.vtu"));
  EXPECT_FALSE(fs::exists(out / "tension/curve.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json.tmp.4194305"));
  EXPECT_FALSE(fs::exists(out / "tension/curve.csv.tmp.4194305"));
  EXPECT_TRUE(fs::exists(out / alive));  // its writer may still be at work
  EXPECT_TRUE(fs::exists(out / "compression/checkpoint.bin"));
}

TEST(Interrupt, ACorruptResultUnderResumeNamesTheFile) {
  TempDir dir;
  std::ofstream(dir.path() / "slow.yaml") << slow_case;
  ASSERT_EQ(run_cdem(dir.path(), "run slow.yaml -o out -q --set test.strain_rate=0.5").status, 0);
  std::ofstream(dir.path() / "out/tension/result.json") << "{\"fingerprint\": ";
  const CliRun r = run_cdem(dir.path(), "run slow.yaml -o out -q --set test.strain_rate=0.5 --resume");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("out/tension/result.json: unreadable result of a finished test"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("delete it"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cdem
