// curve.png through scripts/plot_curve.py (/usr/bin/python3 + matplotlib): a PNG for a valid curve,
// a message (no exception) when it cannot be drawn.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "io/plot.hpp"
#include "yaml_test_files.hpp"

namespace cdem {
namespace {

using test::TempDir;

// A compression-like curve: linear rise to 40 MPa, linear softening to 10 MPa.
std::string synthetic_curve(const TempDir& dir, const std::string& name) {
  std::string text = "time,strain_axial,strain_lateral,stress_axial,kinetic_energy,broken_links\n";
  for (int i = 0; i <= 40; ++i) {
    const double e = 1e-4 * i, s = i <= 20 ? 2e6 * i : 40e6 - 1.5e6 * (i - 20);
    text += std::to_string(0.01 * i) + "," + std::to_string(e) + "," + std::to_string(-0.2 * e) + "," +
            std::to_string(s) + ",1e-6," + std::to_string(i) + "\n";
  }
  return dir.write(name, text);
}

std::string head(const std::string& file, std::size_t n) {
  std::ifstream in(file, std::ios::binary);
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  return bytes.substr(0, static_cast<std::size_t>(in.gcount()));
}

TEST(Plot, WritesAPngOfOneOrTwoCurves) {
  TempDir dir;
  const std::string csv = synthetic_curve(dir, "compression/curve.csv");
  const std::string png = (dir.path() / "compression" / "curve.png").string();
  std::string message = "stale";
  ASSERT_TRUE(plot_curves(plot_curve_script(), png, {{csv, ""}}, message)) << message;
  EXPECT_EQ(message, "");
  EXPECT_EQ(head(png, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  EXPECT_FALSE(std::filesystem::exists(png + ".tmp"));
  // Labels reach the script verbatim (no shell): quotes, spaces and $ are harmless.
  const std::string second = synthetic_curve(dir, "it's a $(test)/curve.csv");
  const std::string both = (dir.path() / "both.png").string();
  ASSERT_TRUE(plot_curves(plot_curve_script(), both, {{csv, "C50 'dry'"}, {second, "$HOME \"wet\""}}, message))
      << message;
  EXPECT_EQ(head(both, 4), "\x89PNG");
}

TEST(Plot, AMissingOrMalformedCurveGivesAMessage) {
  TempDir dir;
  const std::string png = (dir.path() / "curve.png").string();
  std::string message;
  EXPECT_FALSE(plot_curves(plot_curve_script(), png, {{(dir.path() / "none.csv").string(), "x"}}, message));
  EXPECT_CONTAINS(message, "curve.png not written: plot_curve: cannot read");
  EXPECT_CONTAINS(message, "none.csv");
  const std::string bad = dir.write("bad.csv", "time,strain_axial\n0,1\n");
  EXPECT_FALSE(plot_curves(plot_curve_script(), png, {{bad, "x"}}, message));
  EXPECT_CONTAINS(message, "header lacks");
  EXPECT_FALSE(plot_curves((dir.path() / "no_script.py").string(), png, {{bad, "x"}}, message));
  EXPECT_CONTAINS(message, "no_script.py");
  EXPECT_FALSE(std::filesystem::exists(png));
}

// An installed program (P/bin/cdem) finds P/share/cdem/scripts; a program in its build tree, whose
// relative folder holds no script, the source tree's; an override wins.
TEST(Plot, TheScriptsAreFoundBesideTheProgramThenInTheSourceTree) {
  TempDir dir;
  dir.write("prefix/share/cdem/scripts/plot_curve.py", "#\n");
  dir.write("source/scripts/plot_curve.py", "#\n");
  const std::string base = dir.path().string(), prefix = base + "/prefix", source = base + "/source/scripts";
  const std::string rel = "../share/cdem/scripts";
  EXPECT_EQ(find_scripts_dir("", prefix + "/bin/cdem", rel, source), prefix + "/share/cdem/scripts");
  EXPECT_EQ(find_scripts_dir("", base + "/build/cdem", rel, source), source);
  EXPECT_EQ(find_scripts_dir("/elsewhere", prefix + "/bin/cdem", rel, source), "/elsewhere");
  // Neither holds it: the installed place, for the message to name.
  EXPECT_EQ(find_scripts_dir("", base + "/other/bin/cdem", rel, base + "/none"),
            base + "/other/share/cdem/scripts");
}

}  // namespace
}  // namespace cdem
