// The grid of `cdem sweep`: --vary texts split into values (brackets kept whole), the combinations
// in order, the run folders' names and the tables, and the refusals that name the --vary.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/sweep_grid.hpp"
#include "io/sweep_table.hpp"

namespace cdem {
namespace {

using Values = std::vector<std::string>;

TEST(SweepGrid, SplitsValuesAtTopLevelCommasOnly) {
  const SweepAxis a = parse_vary("material.softening=3, 6 ,13");
  EXPECT_EQ(a.key, "material.softening");
  EXPECT_EQ(a.values, (Values{"3", "6", "13"}));
  const SweepAxis b = parse_vary("specimen.size=[0.6,0.3,0.3],[0.25, 0.5, 0.5]");
  EXPECT_EQ(b.values, (Values{"[0.6,0.3,0.3]", "[0.25, 0.5, 0.5]"}));
  const SweepAxis c = parse_vary("material.micro_macro={alpha: 4, beta: 3},'a,b'");
  EXPECT_EQ(c.values, (Values{"{alpha: 4, beta: 3}", "'a,b'"}));
  EXPECT_EQ(parse_vary("test.type=elastic").values, (Values{"elastic"}));
}

TEST(SweepGrid, RefusesMalformedVaryNamingIt) {
  for (const char* bad : {"material.softening", "=3,4", "material.softening=", "material.softening=3,,4",
                          "material.softening=3,", "specimen.size=[0.1,0.2"}) {
    try {
      parse_vary(bad);
      ADD_FAILURE() << "accepted --vary " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--vary"), std::string::npos) << e.what();
    }
  }
}

TEST(SweepGrid, CombinationsRunTheFirstAxisSlowest) {
  const std::vector<SweepAxis> axes = {parse_vary("a.x=1,2"), parse_vary("b.y=p,q,r")};
  const auto grid = sweep_grid(axes);
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0], (Values{"1", "p"}));
  EXPECT_EQ(grid[2], (Values{"1", "r"}));
  EXPECT_EQ(grid[3], (Values{"2", "p"}));
  EXPECT_EQ(sweep_overrides(axes, grid[4]), (Values{"a.x=2", "b.y=q"}));
  EXPECT_EQ(sweep_run_name(4, axes, grid[4]), "004_x=2_y=q");
  EXPECT_EQ(sweep_run_name(0, {parse_vary("specimen.size=[0.6,0.3,0.3]")}, {"[0.6,0.3,0.3]"}), "000_size=-0.6-0.3-0.3-");
  EXPECT_THROW(sweep_grid({parse_vary("a.x=1"), parse_vary("a.x=2")}), InputError);
}

TEST(SweepTable, OneRowPerRunAndTestWithTheVariedValuesFirst) {
  const std::vector<SweepAxis> axes = {parse_vary("material.softening=3,6")};
  SweepRecord ok;
  ok.run = "000_softening=3";
  ok.values = {"3"};
  ok.test = "compression";
  ok.young_modulus = 30.4e9;
  ok.peak_stress = 66.5e6;
  ok.ductility_D05 = 2.1e-3;
  ok.steps = 100;
  SweepRecord failed;
  failed.run = "001_softening=6";
  failed.values = {"6"};
  failed.error = "unstable, at step 5";
  const std::string csv = sweep_csv(axes, {ok, failed});
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "run,material.softening,test,young_modulus,poisson_ratio,peak_stress,"
                                           "peak_strain,ductility_D05,steps,wall_seconds,quasi_static,error");
  EXPECT_NE(csv.find("000_softening=3,3,compression,3.04e+10,0,66500000,0,0.0021,100,0.000,true,\n"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find("001_softening=6,6,,,,,,,,,,\"unstable, at step 5\"\n"), std::string::npos) << csv;
  const std::string md = sweep_markdown(axes, {ok, failed});
  EXPECT_NE(md.find("| 000_softening=3 | 3 | compression | 30.4 | 0 | 66.5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("failed: unstable"), std::string::npos) << md;
}

}  // namespace
}  // namespace cdem
