// `cdem sweep` end to end on the small specimen: a two-value sweep whose runs are those of `cdem
// run` bit for bit, its tables and overlay, --resume keeping finished runs, and bad --vary refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::TempDir;

// A short elastic test: enough curve rows for the fit, a few hundred steps.
const std::string fast_elastic = "--set test.type=elastic --set test.strain_rate_elastic=0.5 "
                                 "--set test.elastic_max_strain=1e-4 --set output.progress_every_seconds=0";

TEST(SweepCommand, TwoValuesGiveTheRunsOfCdemRunAndTheirTables) {
  TempDir dir;
  const std::string small = quote(example("c50_small.yaml"));
  const CliRun s = run_cdem(dir.path(), "sweep " + small + " -o sw -q " + fast_elastic +
                                            " --vary material.poisson_ratio=0.15,0.2 --threads 2");
  ASSERT_EQ(s.status, 0) << describe(s);
  const fs::path sw = dir.path() / "sw";
  const std::string csv = read_text(sw / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  EXPECT_EQ(csv.substr(0, csv.find('\n')).substr(0, 35), "run,material.poisson_ratio,test,you");
  EXPECT_NE(csv.find("\n000_poisson_ratio=0.15,0.15,elastic,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n001_poisson_ratio=0.2,0.2,elastic,"), std::string::npos) << csv;
  EXPECT_NE(read_text(sw / "sweep.md").find("| 001_poisson_ratio=0.2 | 0.2 | elastic |"), std::string::npos);
  EXPECT_EQ(read_text(sw / "elastic_curves.png").substr(1, 3), "PNG");

  // The input nu moves the measured one the same way (Eq. 2 lowers Ks/Kn as nu rises).
  const auto low = nlohmann::json::parse(read_text(sw / "000_poisson_ratio=0.15/summary.json"));
  const auto high = nlohmann::json::parse(read_text(sw / "001_poisson_ratio=0.2/summary.json"));
  EXPECT_LT(low["elastic"]["poisson_ratio"].get<double>(), high["elastic"]["poisson_ratio"].get<double>());

  // The same run by `cdem run`, on one thread: the same curve, byte for byte.
  const CliRun r = run_cdem(dir.path(), "run " + small + " -o single -q " + fast_elastic +
                                            " --set material.poisson_ratio=0.2 --threads 1");
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(read_text(dir.path() / "single/elastic/curve.csv"), read_text(sw / "001_poisson_ratio=0.2/elastic/curve.csv"));

  // --resume keeps both finished runs: nothing is run again, the tables are the same.
  const CliRun again = run_cdem(dir.path(), "sweep " + small + " -o sw " + fast_elastic +
                                                " --vary material.poisson_ratio=0.15,0.2 --resume");
  ASSERT_EQ(again.status, 0) << describe(again);
  EXPECT_NE(again.err.find("finished in an earlier run, kept"), std::string::npos) << again.err;
  EXPECT_EQ(read_text(sw / "sweep.csv").substr(0, 200), csv.substr(0, 200));
}

TEST(SweepCommand, BadVaryExitsTwoNamingIt) {
  TempDir dir;
  const std::string small = quote(example("c50_small.yaml"));
  struct Case {
    const char* vary;
    const char* expect;
  };
  for (const Case& c : {Case{"material.sofening=3,6", "did you mean 'softening'"},
                        Case{"material.softening=3,abc", "expected a number"},
                        Case{"material.softening=", "no values"}, Case{"material.softening=3,,6", "is empty"}}) {
    const CliRun r = run_cdem(dir.path(), "sweep " + small + " -o sw --vary " + quote(c.vary));
    EXPECT_EQ(r.status, 2) << c.vary << "\n" << describe(r);
    EXPECT_NE(r.err.find("--vary material.s"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path() / "sw" / "sweep.csv"));
  }
}

}  // namespace
}  // namespace cdem
