// `cdem run` end to end on a tiny specimen: the output files of docs/design.md (read back with real
// readers), a run stopped and resumed from its checkpoint ending with the same curve, bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::TempDir;

// A few hundred DEs under fast tension: a few thousand steps to the post-peak stop.
const char* tiny_case = R"(specimen:
  shape: box
  size: [0.12, 0.06, 0.06]
  element_size: 0.04
  platen_thickness: 0.012
material:
  young_modulus: 30e9
  poisson_ratio: 0.2
  tension_cutoff: 3.65e6
  cohesion: 14e6
  softening: 3
test:
  type: tension
  strain_rate: 0.5
  stop: {post_peak_stress_ratio: 0.5, max_strain: 0.004}
output:
  vtk_every_strain: 1.0e-4
  progress_every_seconds: 0
)";

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

nlohmann::json read_json(const fs::path& file) { return nlohmann::json::parse(read_text(file)); }

TEST(RunCommand, WritesTheSummaryCurvePlotAndDamageSeries) {
  TempDir dir;
  write(dir.path() / "tiny.yaml", tiny_case);
  const CliRun r = run_cdem(dir.path(), "run tiny.yaml -o out");
  ASSERT_EQ(r.status, 0) << describe(r);
  const fs::path out = dir.path() / "out";

  const nlohmann::json s = read_json(out / "summary.json");
  for (const char* key : {"young_modulus", "poisson_ratio", "peak_stress", "peak_strain", "steps", "wall_seconds"})
    EXPECT_TRUE(s["tension"].contains(key)) << key;
  for (const char* key : {"n_particles", "n_links", "coordination", "lambda", "compactness", "radius_min",
                          "radius_max", "radius_mean"})
    EXPECT_TRUE(s["specimen"].contains(key)) << key;
  EXPECT_EQ(s["tension"]["stop_reason"], "post_peak");
  EXPECT_GT(s["tension"]["peak_stress"].get<double>(), 0.0);

  const std::string curve = read_text(out / "tension/curve.csv");
  EXPECT_EQ(curve.substr(0, curve.find('\n')), "time,strain_axial,strain_lateral,stress_axial,kinetic_energy,broken_links");
  EXPECT_GT(std::count(curve.begin(), curve.end(), '\n'), 20);
  const std::string png = read_text(out / "tension/curve.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_TRUE(fs::exists(out / "packing.csv"));
  EXPECT_FALSE(fs::exists(out / "tension/checkpoint.bin"));  // removed once the test finished

  // ParaView's files through the real VTK reader: the last snapshot shows the cracked links.
  const std::string script = std::string(CDEM_SOURCE_DIR) + "/tests/support/read_vtk.py";
  const fs::path json = dir.path() / "vtk.json";
  const std::string cmd = "/usr/bin/python3 " + quote(script) + " " + quote((out / "tension/damage.pvd").string()) +
                          " >" + quote(json.string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "read_vtk.py failed (apt-get install python3-vtk9)";
  const nlohmann::json v = read_json(json);
  ASSERT_GE(v["steps"].size(), 2u);
  const std::size_t n = s["specimen"]["n_particles"];
  double max_damage = 0, first_damage = 0;
  for (const auto& step : v["steps"]) {
    EXPECT_EQ(step["points"].get<std::size_t>(), n);
    for (const char* field : {"radius", "displacement", "velocity", "damage"})
      EXPECT_TRUE(step["arrays"].contains(field)) << field;
  }
  for (const auto& d : v["steps"].front()["arrays"]["damage"]["values"]) first_damage = std::max(first_damage, d[0].get<double>());
  for (const auto& d : v["steps"].back()["arrays"]["damage"]["values"]) max_damage = std::max(max_damage, d[0].get<double>());
  EXPECT_EQ(first_damage, 0.0);
  EXPECT_GT(max_damage, 0.0);
}

TEST(RunCommand, AResumedRunEndsWithTheCurveOfAnUninterruptedOne) {
  TempDir dir;
  write(dir.path() / "tiny.yaml", tiny_case);
  const CliRun whole = run_cdem(dir.path(), "run tiny.yaml -o whole");
  ASSERT_EQ(whole.status, 0) << describe(whole);
  const nlohmann::json s = read_json(dir.path() / "whole/summary.json");
  const std::uint64_t steps = s["tension"]["steps"];

  const CliRun first = run_cdem(dir.path(), "run tiny.yaml -o parts --stop-after-steps " + std::to_string(steps / 2));
  ASSERT_EQ(first.status, 0) << describe(first);
  EXPECT_TRUE(fs::exists(dir.path() / "parts/tension/checkpoint.bin"));
  EXPECT_FALSE(fs::exists(dir.path() / "parts/summary.json"));
  const CliRun second = run_cdem(dir.path(), "run tiny.yaml -o parts --resume --threads 2");
  ASSERT_EQ(second.status, 0) << describe(second);
  EXPECT_NE(second.err.find("resumed from"), std::string::npos) << second.err;
  EXPECT_EQ(read_text(dir.path() / "parts/tension/curve.csv"), read_text(dir.path() / "whole/tension/curve.csv"));
  EXPECT_EQ(read_json(dir.path() / "parts/summary.json")["tension"]["steps"].get<std::uint64_t>(), steps);

  // A finished test is kept as it is by a later --resume.
  const CliRun again = run_cdem(dir.path(), "run tiny.yaml -o parts --resume");
  ASSERT_EQ(again.status, 0) << describe(again);
  EXPECT_NE(again.err.find("finished in an earlier run"), std::string::npos) << again.err;
}

TEST(RunCommand, ACheckpointOfAnotherCaseIsRefused) {
  TempDir dir;
  write(dir.path() / "tiny.yaml", tiny_case);
  ASSERT_EQ(run_cdem(dir.path(), "run tiny.yaml -o out --stop-after-steps 50").status, 0);
  const CliRun r = run_cdem(dir.path(), "run tiny.yaml -o out --resume --set material.softening=4");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("checkpoint.bin"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("another case"), std::string::npos) << r.err;
}

// The elastic test at its default rate passes its quasi-static indicators; run at the compression
// rate of the examples (0.5/s) its kinetic energy is several times 1e-3 of the elastic energy over
// the fit window: a warning names the key to lower, and summary.json says so.
TEST(RunCommand, AnElasticTestRunTooFastIsFlagged) {
  TempDir dir;
  const std::string small = quote(example("c50_small.yaml")) + " --set test.type=elastic --threads 2 -q";
  const CliRun slow = run_cdem(dir.path(), "run " + small + " -o slow");
  ASSERT_EQ(slow.status, 0) << describe(slow);
  const nlohmann::json s = read_json(dir.path() / "slow/summary.json");
  EXPECT_TRUE(s["elastic"]["quasi_static"]["ok"].get<bool>()) << s["elastic"]["quasi_static"];
  EXPECT_LT(s["elastic"]["quasi_static"]["max_kinetic_to_elastic"].get<double>(), 1e-3);
  EXPECT_TRUE(s["warnings"].empty());
  EXPECT_EQ(slow.err.find("warning"), std::string::npos) << slow.err;

  const CliRun fast = run_cdem(dir.path(), "run " + small + " -o fast --set test.strain_rate_elastic=0.5");
  ASSERT_EQ(fast.status, 0) << describe(fast);
  const nlohmann::json f = read_json(dir.path() / "fast/summary.json");
  EXPECT_FALSE(f["elastic"]["quasi_static"]["ok"].get<bool>());
  EXPECT_GT(f["elastic"]["quasi_static"]["max_kinetic_to_elastic"].get<double>(), 3e-3);
  ASSERT_EQ(f["warnings"].size(), 1u);
  EXPECT_NE(f["warnings"][0].get<std::string>().find("test.strain_rate_elastic"), std::string::npos) << f["warnings"];
  EXPECT_NE(fast.err.find("elastic: warning: not quasi-static"), std::string::npos) << fast.err;
}

TEST(RunCommand, BadInputNamesTheKeyAndExitsTwo) {
  TempDir dir;
  write(dir.path() / "tiny.yaml", tiny_case);
  CliRun r = run_cdem(dir.path(), "run tiny.yaml -o out --set test.type=shear");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("test.type"), std::string::npos) << r.err;
  r = run_cdem(dir.path(), "run tiny.yaml -o out --set test.ramp_strain=0.01");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("test.ramp_strain"), std::string::npos) << r.err;
  r = run_cdem(dir.path(), "run tiny.yaml -o out --set material.poisson_ratio=0.3");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("material.poisson_ratio"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cdem
