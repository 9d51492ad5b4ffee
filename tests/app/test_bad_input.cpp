// The bad-input suite (docs/reliability.md): one case per class of input a user gets wrong, each
// through the real command line. Every one must exit 2 with one message that says where (the file
// and line, or the --set), what (the key) and how to fix it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/cli_runner.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::TempDir;

struct BadInput {
  const char* what;                     // the class of input
  std::vector<std::pair<const char*, const char*>> files;  // written into the folder first
  const char* args;                     // cdem's arguments
  std::vector<const char*> message;     // each must appear in stderr
};

const char* small_box = "specimen: {size: [0.12, 0.06, 0.06], element_size: 0.04, platen_thickness: 0.012}\n";

std::vector<BadInput> cases() {
  return {
      // Files.
      {"a missing case file", {}, "run nothing.yaml -o out", {"cannot open case file 'nothing.yaml'", "No such file"}},
      {"malformed YAML", {{"c.yaml", "specimen:\n  size: [1, 2\n"}}, "run c.yaml -o out", {"c.yaml:", "malformed YAML"}},
      {"an empty case file", {{"c.yaml", "# nothing yet\n"}}, "run c.yaml -o out",
       {"c.yaml: the case is empty", "examples/c50_reference.yaml is a complete case"}},
      // Keys.
      {"a misspelt key", {{"c.yaml", "material:\n  youngs_modulus: 30e9\n"}}, "run c.yaml -o out",
       {"c.yaml:2: material.youngs_modulus: unknown key (did you mean 'young_modulus'?)"}},
      {"a key the shape does not use", {{"c.yaml", "specimen: {shape: cylinder, size: [1, 1, 1]}\n"}}, "pack c.yaml -o out",
       {"c.yaml:1: specimen.size: does not apply to shape cylinder: remove the key"}},
      {"a mesh key for a packing file", {{"p.csv", "x,y,z,r\n0,0,0,0.01\n0.02,0,0,0.01\n"},
                                         {"c.yaml", "specimen:\n  shape: packing\n  file: p.csv\n  element_size: 0.01\n"}},
       "pack c.yaml -o out", {"c.yaml:4: specimen.element_size: does not apply to shape packing: remove the key"}},
      // Values.
      {"a modulus in GPa", {{"c.yaml", "material:\n  young_modulus: 30\n"}}, "run c.yaml -o out",
       {"c.yaml:2: material.young_modulus: expected a number in [1e+06, 1e+13] Pa (30 GPa is 30e9), got 30"}},
      {"an overflowing density", {{"c.yaml", "material: {density: 1e308}\n"}}, "run c.yaml -o out",
       {"c.yaml:1: material.density: expected a number in [100, 100000] kg/m^3, got 1e308"}},
      {"an impact, not a lab test", {{"c.yaml", "test: {strain_rate: 1e308}\n"}}, "run c.yaml -o out",
       {"c.yaml:1: test.strain_rate: expected a number in (0, 100] /s"}},
      {"a curve interval that would never end", {{"c.yaml", small_box}}, "run c.yaml -o out --set output.curve_every_strain=1e-30",
       {"--set output.curve_every_strain: output.curve_every_strain: expected a number >= 1e-08", "curve rows"}},
      {"a radius ratio that never packs", {{"c.yaml", small_box}}, "pack c.yaml -o out --set specimen.radius_ratio=1e308",
       {"--set specimen.radius_ratio: specimen.radius_ratio: expected a number in [1, 10]"}},
      {"a specimen too large for memory", {{"c.yaml", "specimen: {tets_per_width: 60}\n"}}, "pack c.yaml -o out",
       {"c.yaml:1: specimen.tets_per_width: the mesh of about", "above specimen.max_particles = 2e+06",
        "raise specimen.max_particles"}},
      {"an unreachable coordination", {{"p.csv", "x,y,z,r\n0,0,0,0.01\n1,0,0,0.01\n0,1,0,0.01\n"},
                                       {"c.yaml", "specimen:\n  shape: packing\n  file: p.csv\n  coordination_over: all\n"}},
       "pack c.yaml -o out", {"c.yaml: specimen.coordination = 12: cannot be reached"}},
      // --set.
      {"a --set without a value", {{"c.yaml", small_box}}, "run c.yaml -o out --set material.softening",
       {"--set 'material.softening': expected key.path=value"}},
      {"a --set of the wrong type", {{"c.yaml", small_box}}, "run --set material.softening=soft c.yaml -o out",
       {"--set material.softening: material.softening: expected a number in [0, 10000], got 'soft'"}},
      // Threads.
      {"far too many threads", {{"c.yaml", small_box}}, "run c.yaml -o out --threads 10000",
       {"--threads 10000: expected at most", "hardware threads"}},
      // Output folder.
      {"an output folder that is a file", {{"c.yaml", small_box}, {"taken", "x"}}, "pack c.yaml -o taken",
       {"cannot create the output directory 'taken'", "give -o a folder"}},
      // Packing CSV.
      {"a packing row that is not a sphere", {{"p.csv", "x,y,z,r\n0,0,0,0.01\n0,0,1,-2\n"},
                                              {"c.yaml", "specimen: {shape: packing, file: p.csv}\n"}},
       "pack c.yaml -o out", {"p.csv:3", "r"}},
      {"two spheres at one centre", {{"p.csv", "x,y,z,r\n0,0,0,0.01\n0.02,0,0,0.01\n0,0,0,0.01\n"},
                                     {"c.yaml", "specimen: {shape: packing, file: p.csv}\n"}},
       "pack c.yaml -o out", {"p.csv: spheres 0 and 2 of the packing have the same centre"}},
      {"a packing of one sphere", {{"p.csv", "x,y,z,r\n0,0,0,0.01\n"}, {"c.yaml", "specimen: {shape: packing, file: p.csv}\n"}},
       "pack c.yaml -o out", {"p.csv: the packing has 1 sphere(s): at least 2 are needed"}},
      // Gmsh geometry.
      {"a geometry file that does not exist", {{"c.yaml", "specimen: {shape: mesh, file: part.geo}\n"}}, "pack c.yaml -o out",
       {"c.yaml:1: specimen.file: expected a Gmsh mesh or geometry file, but", "part.geo' is not a file"}},
      {"a surface that is not closed", {{"open.geo", "Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {0,1,0};\n"
                                                     "Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,1};\n"
                                                     "Curve Loop(1) = {1,2,3}; Plane Surface(1) = {1};\n"},
                                        {"c.yaml", "specimen: {shape: mesh, file: open.geo, element_size: 0.2}\n"}},
       "pack c.yaml -o out", {"open.geo", "volume"}},
      // Law files.
      {"a law path that would fill the disk", {{"l.yaml", "path:\n  - repeat: 1000000\n    path: [{steps: 1000}]\n"}},
       "law l.yaml -o out", {"l.yaml:2: path[0].repeat: the path would take more than 10000000 increments"}},
      {"a law motion that overflows", {{"l.yaml", "path:\n  - {translate_b: [1e308, 0, 0], steps: 1}\n"}}, "law l.yaml -o out",
       {"l.yaml:2: path[0].translate_b[0]: expected a number in [-120, 120] m"}},
      // Checkpoints.
      {"a checkpoint that is not one", {{"c.yaml", small_box}, {"out/compression/checkpoint.bin", "not a checkpoint"}},
       "run c.yaml -o out --resume -q", {"out/compression/checkpoint.bin: not a cdem checkpoint", "rerun without --resume"}},
  };
}

TEST(BadInput, EveryClassExitsTwoNamingWhereWhatAndTheFix) {
  for (const BadInput& b : cases()) {
    TempDir dir;
    for (const auto& [name, text] : b.files) {
      fs::create_directories((dir.path() / name).parent_path());
      std::ofstream(dir.path() / name) << text;
    }
    const CliRun r = run_cdem(dir.path(), b.args);
    EXPECT_EQ(r.status, 2) << b.what << "\n" << describe(r);
    for (const char* m : b.message) EXPECT_NE(r.err.find(m), std::string::npos) << b.what << ": '" << m << "'\n" << r.err;
    // One message, on one line: nothing else on stderr, nothing on stdout.
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << b.what << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("cdem: error: ", 0), 0u) << b.what << "\n" << r.err;
  }
}

}  // namespace
}  // namespace cdem
