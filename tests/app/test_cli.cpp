// End-to-end tests of the command line (docs/design.md "Command line", "Law file"): the binary is run in
// a temporary folder and its exit status, messages and law.csv are checked. The examples under
// examples/ are part of the contract: every law_*.yaml must run and reach the states it describes.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "input/case.hpp"
#include "app/cli_runner.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

const std::string law_csv_header = "step,ux,uy,uz,rax,ray,raz,rbx,rby,rbz,fn,fsx,fsy,fsz,mx,my,mz,state,damage";

std::vector<fs::path> law_examples() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(CDEM_SOURCE_DIR) / "examples")) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("law_") && name.ends_with(".yaml")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// law.csv, split into its header and its rows of fields.
struct LawCsv {
  std::string header;
  std::vector<std::vector<std::string>> rows;

  static constexpr int fn = 10, fsx = 11, mx = 14, state = 17;
  double number(std::size_t row, int column) const { return std::stod(rows[row][column]); }
  double norm3(std::size_t row, int first) const {
    return std::hypot(number(row, first), number(row, first + 1), number(row, first + 2));
  }
  // The states in the order they are reached, each run of equal states once.
  std::vector<std::string> state_sequence() const {
    std::vector<std::string> seq;
    for (const auto& r : rows)
      if (seq.empty() || seq.back() != r[state]) seq.push_back(r[state]);
    return seq;
  }
};

LawCsv read_law_csv(const fs::path& file) {
  LawCsv csv;
  std::istringstream in(read_text(file));
  std::getline(in, csv.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream ls(line);
    for (std::string f; std::getline(ls, f, ',');) fields.push_back(f);
    csv.rows.push_back(fields);
  }
  return csv;
}

long total_steps(const LawCase& law) {
  long n = 0;
  for (const LawSegment& s : law.path) n += s.steps;
  return n;
}

TEST(Cli, VersionPrintsTheVersion) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "--version");
  EXPECT_EQ(r.status, 0) << describe(r);
  EXPECT_CONTAINS(r.out, "cdem " CDEM_VERSION);
}

TEST(Cli, HelpListsTheCommands) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "--help");
  EXPECT_EQ(r.status, 0) << describe(r);
  EXPECT_CONTAINS(r.out, "law");
  EXPECT_CONTAINS(r.out, "bench");
}

TEST(Cli, LawHelpNamesTheCommonOptions) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "law --help");
  EXPECT_EQ(r.status, 0) << describe(r);
  EXPECT_CONTAINS(r.out, "--set");
  EXPECT_CONTAINS(r.out, "--threads");
}

TEST(Cli, NoCommandIsBadInput) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "");
  EXPECT_EQ(r.status, 2) << describe(r);
}

// Every example runs and writes law.csv: the header of docs/design.md, row 0 plus one row per step,
// 19 fields per row, and only the five states.
TEST(Cli, EveryLawExampleWritesLawCsv) {
  const std::vector<fs::path> files = law_examples();
  ASSERT_GE(files.size(), 6u) << "examples/law_*.yaml";
  TempDir dir;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::string name = file.stem().string();
    const CliRun r = run_cdem(dir.path(), "law " + quote(file.string()) + " -o out/" + name);
    ASSERT_EQ(r.status, 0) << describe(r);
    EXPECT_CONTAINS(r.out, "law: ");
    const LawCsv csv = read_law_csv(dir.path() / "out" / name / "law.csv");
    EXPECT_EQ(csv.header, law_csv_header);
    const LawCase law = load_law_case(file.string());
    EXPECT_EQ(static_cast<long>(csv.rows.size()), 1 + total_steps(law));
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
      ASSERT_EQ(csv.rows[i].size(), 19u) << "row " << i;
      ASSERT_EQ(csv.rows[i][0], std::to_string(i));
      const std::string& s = csv.rows[i][LawCsv::state];
      ASSERT_TRUE(s == "intact" || s == "damaged" || s == "broken" || s == "contact" || s == "none")
          << "row " << i << ": " << s;
    }
  }
}

// Runs one example into a fresh folder and returns its law.csv.
LawCsv run_example(const TempDir& dir, const std::string& name) {
  const CliRun r = run_cdem(dir.path(), "law " + quote(example(name + ".yaml")) + " -o out");
  EXPECT_EQ(r.status, 0) << describe(r);
  return read_law_csv(dir.path() / "out" / "law.csv");
}

using States = std::vector<std::string>;

TEST(Cli, TensionSofteningPeaksAtTSintThenBreaks) {
  TempDir dir;
  const LawCsv csv = run_example(dir, "law_tension_softening");
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.state_sequence(), (States{"intact", "damaged", "broken"}));
  const LawCase law = load_law_case(example("law_tension_softening.yaml"));
  const double r = std::min(law.radius_a, law.radius_b);
  const double peak = law.material.tension_cutoff * std::numbers::pi * r * r;  // T Sint
  double max_tension = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) max_tension = std::max(max_tension, -csv.number(i, LawCsv::fn));
  EXPECT_NEAR(max_tension, peak, 1e-6 * peak);
  EXPECT_EQ(csv.number(csv.rows.size() - 1, LawCsv::fn), 0.0);  // ruptured: no force
}

TEST(Cli, ShearCompressionBreaksThenSlidesWithFriction) {
  TempDir dir;
  const LawCsv csv = run_example(dir, "law_shear_compression");
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.state_sequence(), (States{"intact", "broken"}));
  const std::size_t last = csv.rows.size() - 1;
  const double fn = csv.number(last, LawCsv::fn);
  EXPECT_GT(fn, 0);  // the broken link still carries the compression
  const LawCase law = load_law_case(example("law_shear_compression.yaml"));
  const double tan_phi_c = std::tan(law.material.friction_angle_contact * std::numbers::pi / 180);
  EXPECT_NEAR(csv.norm3(last, LawCsv::fsx), fn * tan_phi_c, 1e-9 * fn);  // sliding on the Coulomb cap
}

TEST(Cli, ShearTensionBreaksAndOpens) {
  TempDir dir;
  const LawCsv csv = run_example(dir, "law_shear_tension");
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.state_sequence(), (States{"intact", "broken"}));
  const std::size_t last = csv.rows.size() - 1;
  EXPECT_EQ(csv.number(last, LawCsv::fn), 0.0);
  EXPECT_EQ(csv.norm3(last, LawCsv::fsx), 0.0);
}

TEST(Cli, RollingCyclicPlateausAtMplasAndStaysIntact) {
  TempDir dir;
  const LawCsv csv = run_example(dir, "law_rolling_cyclic");
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.state_sequence(), (States{"intact"}));
  const LawCase law = load_law_case(example("law_rolling_cyclic.yaml"));
  const double r = std::min(law.radius_a, law.radius_b);
  const double mplas = law.material.mtl.eta * law.material.tension_cutoff * std::numbers::pi * r * r * r / 4;
  double max_moment = 0, min_mz = 0, max_mz = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    max_moment = std::max(max_moment, csv.norm3(i, LawCsv::mx));
    min_mz = std::min(min_mz, csv.number(i, LawCsv::mx + 2));
    max_mz = std::max(max_mz, csv.number(i, LawCsv::mx + 2));
  }
  EXPECT_NEAR(max_moment, mplas, 1e-9 * mplas);
  EXPECT_NEAR(max_mz, mplas, 1e-9 * mplas);  // yields on both sides
  EXPECT_NEAR(min_mz, -mplas, 1e-9 * mplas);
}

TEST(Cli, TwistCarriesNothing) {
  TempDir dir;
  const LawCsv csv = run_example(dir, "law_twist");
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.state_sequence(), (States{"intact"}));
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    ASSERT_EQ(csv.number(i, LawCsv::fn), 0.0) << "row " << i;
    ASSERT_EQ(csv.norm3(i, LawCsv::fsx), 0.0) << "row " << i;
    ASSERT_EQ(csv.norm3(i, LawCsv::mx), 0.0) << "row " << i;
  }
}

TEST(Cli, ContactIsMadeAndLost) {
  TempDir dir;
  const LawCsv csv = run_example(dir, "law_contact");
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.state_sequence(), (States{"none", "contact", "none"}));
  for (std::size_t i = 0; i < csv.rows.size(); ++i) ASSERT_GE(csv.number(i, LawCsv::fn), 0.0) << "row " << i;
}

TEST(Cli, UnknownKeyIsBadInputNamingTheKey) {
  TempDir dir;
  const std::string file = dir.write("bad.yaml",
                                     "pair: {radius_a: 0.006, radius_b: 0.004}\n"
                                     "material: {sofening: 13}\n"
                                     "path:\n  - {translate_b: [1.0e-6, 0, 0], steps: 10}\n");
  const CliRun r = run_cdem(dir.path(), "law " + quote(file) + " -o out");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_CONTAINS(r.err, "sofening");
  EXPECT_CONTAINS(r.err, "bad.yaml");
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "law.csv"));
}

TEST(Cli, MissingLawFileIsBadInput) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "law no_such_file.yaml -o out");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_CONTAINS(r.err, "no_such_file.yaml");
}

TEST(Cli, SetWithAWrongTypeIsBadInput) {
  TempDir dir;
  const CliRun r =
      run_cdem(dir.path(), "law " + quote(example("law_tension_softening.yaml")) + " -o out --set material.softening=abc");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_CONTAINS(r.err, "softening");
}

TEST(Cli, SetOverridesAValue) {
  TempDir dir;
  const std::string file = quote(example("law_tension_softening.yaml"));
  const CliRun a = run_cdem(dir.path(), "law " + file + " -o a");
  const CliRun b = run_cdem(dir.path(), "law " + file + " -o b --set material.softening=30");
  ASSERT_EQ(a.status, 0) << describe(a);
  ASSERT_EQ(b.status, 0) << describe(b);
  // A larger zeta is more ductile: the link survives the final opening it broke under.
  EXPECT_EQ(read_law_csv(dir.path() / "a" / "law.csv").state_sequence().back(), "broken");
  EXPECT_EQ(read_law_csv(dir.path() / "b" / "law.csv").state_sequence().back(), "damaged");
}

// `cdem law` drives one pair on one thread (no OpenMP loop runs), so a thread-count comparison tested
// nothing. Instead: two runs write the same bytes (nothing in law.csv depends on the clock, the
// environment or uninitialised memory), and the rows of law_tension_softening.yaml hold the values of
// docs/model.md 1.3-1.4 computed here from the paper's formulas, with the file's E, nu, T, zeta and the
// paper's MTL coefficients (Table 4 caption), not with the program's stiffness code.
TEST(Cli, LawCsvIsRepeatableAndHoldsTheCohesiveNormalLawOfEq2) {
  TempDir dir;
  const std::string file = example("law_tension_softening.yaml");
  const CliRun one = run_cdem(dir.path(), "law " + quote(file) + " -o r1");
  const CliRun two = run_cdem(dir.path(), "law " + quote(file) + " -o r2");
  ASSERT_EQ(one.status, 0) << describe(one);
  ASSERT_EQ(two.status, 0) << describe(two);
  const std::string a = read_text(dir.path() / "r1" / "law.csv"), b = read_text(dir.path() / "r2" / "law.csv");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "two runs of the same law file wrote different law.csv";

  const LawCase law = load_law_case(file);
  const Material& m = law.material;
  ASSERT_EQ(law.link, LawLink::cohesive);
  // Eq. 2 with the MTL's alpha, beta, gamma: Kn = (E Sint / D_init) (1 + a) / (b (1 + nu) + g (1 - a nu)).
  const double alpha = 4.4, beta = 3.34, gamma = 4.57, nu = m.poisson_ratio;
  const double r = std::min(law.radius_a, law.radius_b), sint = std::numbers::pi * r * r;
  const double d_init = law.radius_a + law.radius_b + law.gap;
  const double kn = m.young_modulus * sint / d_init * (1 + alpha) / (beta * (1 + nu) + gamma * (1 - alpha * nu));
  EXPECT_NEAR(kn, 1.7521e8, 1e-4 * 1.7521e8);  // the file's own comment, worked by hand
  const double zeta = m.softening, d_e = m.tension_cutoff * sint / kn, d_max = (1 + zeta) * d_e;

  const LawCsv csv = read_law_csv(dir.path() / "r1" / "law.csv");
  ASSERT_EQ(csv.rows.size(), 3201u);  // 200 + 400 + 400 + 200 + 2000 steps and row 0
  constexpr int ux = 1;
  auto expect_fn = [&](std::size_t row, double expected, const char* what) {
    const double got = csv.number(row, LawCsv::fn);
    EXPECT_NEAR(got, expected, 1e-9 * std::abs(expected)) << "row " << row << " (" << what << "): delta "
                                                            << csv.number(row, ux);
  };
  // Row 100, halfway to the peak: elastic, Fn = -Kn delta (tension negative).
  expect_fn(100, -kn * csv.number(100, ux), "elastic opening");
  EXPECT_EQ(csv.rows[100][LawCsv::state], "intact");
  // Row 400, softening on the envelope Fn = -(Kn / zeta)(delta_max - delta).
  const double soft = csv.number(400, ux);
  ASSERT_GT(soft, d_e);
  expect_fn(400, -(kn / zeta) * (d_max - soft), "softening envelope");
  EXPECT_EQ(csv.rows[400][LawCsv::state], "damaged");
  // Row 800, unloading on the secant from kappa (the opening at row 600) toward D_init:
  // Fn = -Kn2 delta, Kn2 = (Kn / zeta)(delta_max - kappa) / kappa.
  const double kappa = csv.number(600, ux), unload = csv.number(800, ux);
  ASSERT_GT(unload, 0.0);
  ASSERT_LT(unload, kappa);
  expect_fn(800, -(kn / zeta) * (d_max - kappa) / kappa * unload, "secant unloading");
  // Row 1200, closed into compression: Kn restored, Fn = +Kn |delta| = +350 N.
  ASSERT_LT(csv.number(1200, ux), 0.0);
  expect_fn(1200, -kn * csv.number(1200, ux), "compression after damage");
  // Past delta_max the link is broken and carries nothing.
  EXPECT_EQ(csv.rows.back()[LawCsv::state], "broken");
  EXPECT_GT(csv.number(csv.rows.size() - 1, ux), d_max);
}

// The bench packs the reference prism itself: about 8 600-9 000 DEs (docs/model.md 3) with about
// 5.2 links per DE (Z = 12 over the interior, 10.4 over all).
TEST(Cli, BenchPrintsOneJsonLine) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "bench " + quote(example("bench_8600.yaml")) + " --steps 3 --warmup 0 --threads 2");
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_CONTAINS(r.out, "\"steps\":3");
  EXPECT_CONTAINS(r.out, "\"threads\":2");
  const auto number = [&](const std::string& key) {
    const std::size_t at = r.out.find("\"" + key + "\":");
    return at == std::string::npos ? -1.0 : std::stod(r.out.substr(at + key.size() + 3));
  };
  const double particles = number("particles"), links = number("links");
  EXPECT_GE(particles, 8000);
  EXPECT_LE(particles, 10000);
  EXPECT_NEAR(links / particles, 5.2, 0.3);
  // Memory in bytes (not kB): at least the links' state (234 bytes each), and the figures agree.
  const double peak = number("peak_memory_bytes"), per_particle = number("memory_per_particle_bytes");
  EXPECT_GE(peak, 234 * links);
  EXPECT_LT(per_particle, 50e3);
  EXPECT_NEAR(per_particle, peak / particles, 1.0);
  EXPECT_EQ(number("peak_memory_per_rank_bytes"), peak);  // one rank
}

// The peer comparison case needs the peer packing; without it the program names the key to set.
TEST(Cli, BenchOnThePeerPackingNamesTheFileItNeeds) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "bench " + quote(example("bench_peer_packing.yaml")) +
                                            " --steps 1 --warmup 0 --set specimen.file=absent.csv");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_CONTAINS(r.err, "absent.csv");
}

}  // namespace
}  // namespace cdem
