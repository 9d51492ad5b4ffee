// load_case (docs/design.md "Case file"): defaults, values, checks with file:line:key messages, --set.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "input/case.hpp"
#include "input/yaml_schema.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::input_error;
using test::TempDir;

std::string case_error(const TempDir& dir, const std::string& text, const std::vector<std::string>& sets = {}) {
  const std::string file = dir.write("case.yaml", text);
  return input_error([&] { load_case(file, sets); });
}

TEST(CaseLoader, AnEmptyFileIsRefused) {
  TempDir dir;
  for (const char* text : {"", "# nothing\n", "{}\n"})
    EXPECT_CONTAINS(case_error(dir, text), "case.yaml: the case is empty: give at least one section") << text;
  // An empty file with a --set is a case: the override is its content.
  EXPECT_NO_THROW(load_case(dir.write("e.yaml", ""), {"material.softening=3"}));
}

TEST(CaseLoader, EmptySectionGivesTheDefaults) {
  TempDir dir;
  const std::string file = dir.write("case.yaml", "# the defaults\nspecimen: {}\n");
  const Case c = load_case(file);
  const Case d;
  EXPECT_EQ(c.file, file);
  EXPECT_EQ(c.specimen.shape, SpecimenShape::box);
  EXPECT_EQ(c.specimen.size, d.specimen.size);
  EXPECT_EQ(c.specimen.file, "");
  EXPECT_FALSE(c.specimen.element_size.has_value());
  EXPECT_EQ(c.specimen.seed, 1u);
  EXPECT_EQ(c.specimen.target_compactness, 0.615);  // the paper's reference specimen
  EXPECT_EQ(c.specimen.coordination_over, CoordinationCount::interior);
  EXPECT_FALSE(c.test.strain_rate_elastic.has_value());
  EXPECT_DOUBLE_EQ(c.material.young_modulus, d.material.young_modulus);
  EXPECT_DOUBLE_EQ(c.material.poisson_ratio, d.material.poisson_ratio);
  EXPECT_TRUE(c.material.mtl.enabled);
  EXPECT_EQ(c.material.mtl.frame, RollingFrame::carried);
  EXPECT_DOUBLE_EQ(c.material.micro_macro.alpha, 4.4);
  EXPECT_EQ(c.test.types, std::vector<std::string>{"compression"});
  EXPECT_DOUBLE_EQ(c.test.post_peak_stress_ratio, d.test.post_peak_stress_ratio);
  EXPECT_FALSE(c.targets.young_modulus.has_value());
  EXPECT_FALSE(c.targets.ductility_D05.has_value());
  EXPECT_DOUBLE_EQ(c.output.vtk_every_strain, d.output.vtk_every_strain);
  EXPECT_DOUBLE_EQ(c.solver.local_damping, d.solver.local_damping);
  EXPECT_DOUBLE_EQ(c.solver.time_step_safety, d.solver.time_step_safety);
  EXPECT_DOUBLE_EQ(c.solver.verlet_skin, d.solver.verlet_skin);
}

TEST(CaseLoader, ReadsEveryValue) {
  TempDir dir;
  const std::string file = dir.write("case.yaml", R"(
specimen:
  shape: cylinder
  diameter: 0.11
  height: 0.22
  tets_per_width: 6
  element_size: 0.01
  radius_ratio: 2.5
  target_compactness: 0.6
  platen_thickness: 0.02
  coordination: 10
  seed: 42
material:
  young_modulus: 35e9
  poisson_ratio: 0.18
  density: 2500
  micro_macro: {alpha: 4.24, beta: 3.4524, gamma: 5.04}
  tension_cutoff: 4.0e6
  cohesion: 12e6
  softening: 10
  friction_angle_cohesive: 25
  friction_angle_contact: 20
  mtl: {enabled: true, beta_r: 4, eta: 3, frame: paper_literal}
test:
  type: [tension, elastic]
  strain_rate: 0.1
  stop: {post_peak_stress_ratio: 0.5, max_strain: 0.02}
targets:
  young_modulus: 30e9
  poisson_ratio: 0.2
  compressive_strength: 67e6
  tensile_strength: 4.7e6
  ductility_D05: 1.45e-3
output:
  vtk_every_strain: 1.0e-3
solver: {local_damping: 0.1, time_step_safety: 0.5, verlet_skin: 0.2}
)");
  const Case c = load_case(file);
  EXPECT_EQ(c.specimen.shape, SpecimenShape::cylinder);
  EXPECT_DOUBLE_EQ(c.specimen.diameter, 0.11);
  EXPECT_DOUBLE_EQ(c.specimen.height, 0.22);
  EXPECT_DOUBLE_EQ(c.specimen.tets_per_width, 6);
  ASSERT_TRUE(c.specimen.element_size.has_value());
  EXPECT_DOUBLE_EQ(*c.specimen.element_size, 0.01);
  EXPECT_DOUBLE_EQ(c.specimen.radius_ratio, 2.5);
  EXPECT_DOUBLE_EQ(c.specimen.target_compactness, 0.6);
  EXPECT_DOUBLE_EQ(c.specimen.platen_thickness, 0.02);
  EXPECT_DOUBLE_EQ(c.specimen.coordination, 10);
  EXPECT_EQ(c.specimen.seed, 42u);
  EXPECT_DOUBLE_EQ(c.material.young_modulus, 35e9);
  EXPECT_DOUBLE_EQ(c.material.poisson_ratio, 0.18);
  EXPECT_DOUBLE_EQ(c.material.density, 2500);
  EXPECT_DOUBLE_EQ(c.material.micro_macro.alpha, 4.24);  // given: kept although the MTL is on
  EXPECT_DOUBLE_EQ(c.material.micro_macro.beta, 3.4524);
  EXPECT_DOUBLE_EQ(c.material.micro_macro.gamma, 5.04);
  EXPECT_DOUBLE_EQ(c.material.tension_cutoff, 4.0e6);
  EXPECT_DOUBLE_EQ(c.material.cohesion, 12e6);
  EXPECT_DOUBLE_EQ(c.material.softening, 10);
  EXPECT_DOUBLE_EQ(c.material.friction_angle_cohesive, 25);
  EXPECT_DOUBLE_EQ(c.material.friction_angle_contact, 20);
  EXPECT_TRUE(c.material.mtl.enabled);
  EXPECT_DOUBLE_EQ(c.material.mtl.beta_r, 4);
  EXPECT_DOUBLE_EQ(c.material.mtl.eta, 3);
  EXPECT_EQ(c.material.mtl.frame, RollingFrame::paper_literal);
  EXPECT_EQ(c.test.types, (std::vector<std::string>{"tension", "elastic"}));
  EXPECT_DOUBLE_EQ(c.test.strain_rate, 0.1);
  EXPECT_DOUBLE_EQ(c.test.post_peak_stress_ratio, 0.5);
  EXPECT_DOUBLE_EQ(c.test.max_strain, 0.02);
  EXPECT_EQ(c.targets.young_modulus, 30e9);
  EXPECT_EQ(c.targets.poisson_ratio, 0.2);
  EXPECT_EQ(c.targets.compressive_strength, 67e6);
  EXPECT_EQ(c.targets.tensile_strength, 4.7e6);
  EXPECT_EQ(c.targets.ductility_D05, 1.45e-3);
  EXPECT_DOUBLE_EQ(c.output.vtk_every_strain, 1.0e-3);
  EXPECT_DOUBLE_EQ(c.solver.local_damping, 0.1);
  EXPECT_DOUBLE_EQ(c.solver.time_step_safety, 0.5);
  EXPECT_DOUBLE_EQ(c.solver.verlet_skin, 0.2);
}

TEST(CaseLoader, TestTypeMayBeOneWord) {
  TempDir dir;
  const Case c = load_case(dir.write("case.yaml", "test: {type: elastic}\n"));
  EXPECT_EQ(c.test.types, std::vector<std::string>{"elastic"});
}

TEST(CaseLoader, MicroMacroDefaultFollowsTheMtl) {
  TempDir dir;
  const Case off = load_case(dir.write("off.yaml", "material:\n  mtl: {enabled: false}\n"));
  EXPECT_FALSE(off.material.mtl.enabled);
  EXPECT_DOUBLE_EQ(off.material.micro_macro.alpha, 4.24);
  EXPECT_DOUBLE_EQ(off.material.micro_macro.beta, 3.4524);
  EXPECT_DOUBLE_EQ(off.material.micro_macro.gamma, 5.04);

  const Case on = load_case(dir.write("on.yaml", "material:\n  mtl: {enabled: true}\n"));
  EXPECT_DOUBLE_EQ(on.material.micro_macro.alpha, 4.4);
  EXPECT_DOUBLE_EQ(on.material.micro_macro.beta, 3.34);
  EXPECT_DOUBLE_EQ(on.material.micro_macro.gamma, 4.57);

  // Given in part: the rest from the default for that MTL setting.
  const Case part =
      load_case(dir.write("part.yaml", "material:\n  mtl: {enabled: false}\n  micro_macro: {alpha: 4.0}\n"));
  EXPECT_DOUBLE_EQ(part.material.micro_macro.alpha, 4.0);
  EXPECT_DOUBLE_EQ(part.material.micro_macro.beta, 3.4524);
}

TEST(CaseLoader, OutOfRangeNamesFileLineKeyAndRange) {
  TempDir dir;
  const std::string file =
      dir.write("case.yaml", "specimen:\n  shape: box\nmaterial:\n  young_modulus: 30e9\n  poisson_ratio: 0.3\n");
  EXPECT_EQ(input_error([&] { load_case(file); }),
            file +
                ":5: material.poisson_ratio: expected a number in [0, 1/alpha = 0.2273) "
                "(Ks >= 0 needs nu < 1/alpha), got 0.3");
  // The bound follows alpha: 0.22 is fine with the MTL-off coefficients... and not with alpha = 5.
  EXPECT_NO_THROW(load_case(dir.write("ok.yaml", "material: {poisson_ratio: 0.22, mtl: {enabled: false}}\n")));
  EXPECT_CONTAINS(case_error(dir, "material: {micro_macro: {alpha: 5}}\n"),
                  "material.poisson_ratio: expected a number in [0, 1/alpha = 0.2) (Ks >= 0 needs nu < 1/alpha), "
                  "got 0.2 (the default)");
  EXPECT_CONTAINS(case_error(dir, "material:\n  poisson_ratio: -0.1\n"), ":2: material.poisson_ratio:");
}

TEST(CaseLoader, EveryRangeIsChecked) {
  struct Check {
    const char* yaml;
    const char* message;
  };
  const std::vector<Check> checks = {
      {"material: {young_modulus: 0}", "material.young_modulus: expected a number in [1e+06, 1e+13] Pa (30 GPa is 30e9), got 0"},
      {"material: {density: -1}", "material.density: expected a number in [100, 100000] kg/m^3, got -1"},
      {"material: {tension_cutoff: 0}", "material.tension_cutoff: expected a number in (0, 1e+10] Pa (4 MPa is 4e6), got 0"},
      {"material: {cohesion: -1}", "material.cohesion: expected a number in [0, 1e+11] Pa (40 MPa is 40e6), got -1"},
      {"material: {softening: -2}", "material.softening: expected a number in [0, 10000], got -2"},
      {"material: {friction_angle_cohesive: 90}",
       "material.friction_angle_cohesive: expected a number in [0, 90), got 90"},
      {"material: {friction_angle_contact: -1}",
       "material.friction_angle_contact: expected a number in [0, 90), got -1"},
      {"material: {mtl: {beta_r: -1}}", "material.mtl.beta_r: expected a number in [0, 10000], got -1"},
      {"material: {mtl: {eta: -1}}", "material.mtl.eta: expected a number in [0, 10000], got -1"},
      {"material: {mtl: {enabled: maybe}}", "material.mtl.enabled: expected true or false, got 'maybe'"},
      {"material: {mtl: {frame: paper}}", "material.mtl.frame: expected one of carried|paper_literal, got 'paper'"},
      {"material: {micro_macro: {alpha: 0}}", "material.micro_macro.alpha: expected a number in (0, 1000], got 0"},
      {"material: {micro_macro: {beta: -3}}", "material.micro_macro.beta: expected a number in (0, 1000], got -3"},
      {"material: {micro_macro: {gamma: 0}}", "material.micro_macro.gamma: expected a number in (0, 1000], got 0"},
      {"specimen: {radius_ratio: 0.5}", "specimen.radius_ratio: expected a number in [1, 10], got 0.5"},
      {"specimen: {target_compactness: 1}", "specimen.target_compactness: expected a number in [0, 1), got 1"},
      {"specimen: {box_mesh: grid}", "specimen.box_mesh: expected one of structured|unstructured, got 'grid'"},
      {"specimen: {shape: cylinder, box_mesh: structured}",
       "specimen.box_mesh: applies to shape box only (this specimen's shape is cylinder): remove the key"},
      {"specimen: {platen_thickness: -0.1}", "specimen.platen_thickness: expected a number in [0, 1000) m, got -0.1"},
      {"specimen: {coordination: 0}", "specimen.coordination: expected a number in (0, 30], got 0"},
      {"specimen: {tets_per_width: 0.5}", "specimen.tets_per_width: expected a number in [1, 1000], got 0.5"},
      {"specimen: {element_size: 0}", "specimen.element_size: expected a number in (0, 1000] m, got 0"},
      {"specimen: {shape: cylinder, diameter: 0}", "specimen.diameter: expected a number in (0, 1000] m, got 0"},
      {"specimen: {seed: -1}", "specimen.seed: expected a non-negative integer, got '-1'"},
      {"specimen: {shape: sphere}", "specimen.shape: expected one of box|cylinder|mesh|packing, got 'sphere'"},
      {"specimen: {shape: mesh}", "specimen.file: missing: shape mesh needs a Gmsh mesh or geometry file"},
      {"specimen: {shape: packing}", "specimen.file: missing: shape packing needs a CSV file of x,y,z,r"},
      {"test: {strain_rate: 0}", "test.strain_rate: expected a number in (0, 100] /s, got 0"},
      {"test: {type: shear}", "test.type: expected one of compression|tension|elastic, got 'shear'"},
      {"test: {type: [compression, shear]}", "test.type[1]: expected one of compression|tension|elastic, got 'shear'"},
      {"test: {type: [tension, tension]}", "test.type[1]: 'tension' is listed twice"},
      {"test: {type: []}", "test.type: expected one of compression|tension|elastic or a non-empty list of them"},
      {"test: {stop: {post_peak_stress_ratio: 1}}",
       "test.stop.post_peak_stress_ratio: expected a number in (0, 1), got 1"},
      {"test: {stop: {post_peak_stress_ratio: 0}}",
       "test.stop.post_peak_stress_ratio: expected a number in (0, 1), got 0"},
      {"test: {stop: {max_strain: 0}}", "test.stop.max_strain: expected a number in (0, 1], got 0"},
      {"solver: {local_damping: 1}", "solver.local_damping: expected a number in [0, 1), got 1"},
      {"solver: {time_step_safety: 0}", "solver.time_step_safety: expected a number in (0, 1], got 0"},
      {"solver: {time_step_safety: 1.5}", "solver.time_step_safety: expected a number in (0, 1], got 1.5"},
      {"solver: {verlet_skin: 0}", "solver.verlet_skin: expected a number in (0, 1] mean radii, got 0"},
      {"output: {vtk_every_strain: -1}", "output.vtk_every_strain: expected a number > 0, got -1"},
      {"targets: {compressive_strength: 0}", "targets.compressive_strength: expected a number > 0, got 0"},
      // Overflows and values in another unit, accepted before and misreported later.
      {"material: {young_modulus: 30}", "material.young_modulus: expected a number in [1e+06, 1e+13] Pa (30 GPa is 30e9), got 30"},
      {"material: {young_modulus: 1e308}", "material.young_modulus: expected a number in [1e+06, 1e+13]"},
      {"material: {density: 1e308}", "material.density: expected a number in [100, 100000] kg/m^3, got 1e308"},
      {"material: {softening: 1e308}", "material.softening: expected a number in [0, 10000], got 1e308"},
      {"test: {strain_rate: 1e308}", "test.strain_rate: expected a number in (0, 100] /s, got 1e308"},
      {"test: {elastic_max_strain: 1e308}", "test.elastic_max_strain: expected a number in (0, 0.01], got 1e308"},
      {"solver: {verlet_skin: 1e308}", "solver.verlet_skin: expected a number in (0, 1] mean radii, got 1e308"},
      {"specimen: {radius_ratio: 1e308}", "specimen.radius_ratio: expected a number in [1, 10], got 1e308"},
      {"output: {curve_every_strain: 1e-30}",
       "output.curve_every_strain: expected a number >= 1e-08 (a test to strain 0.01 would take more than 1e+06 curve "
       "rows), got 1e-30"},
      {"output: {vtk_every_strain: 1e-30}",
       "output.vtk_every_strain: expected a number >= 1e-06 (a test to strain 0.01 would write more than 10000 "
       "snapshots), got 1e-30"},
      // Keys the shape does not use.
      {"specimen: {shape: cylinder, size: [1, 1, 1]}", "specimen.size: does not apply to shape cylinder: remove the key"},
      {"specimen: {diameter: 0.1}", "specimen.diameter: does not apply to shape box: remove the key"},
      {"specimen: {max_particles: 1}", "specimen.max_particles: expected a number >= 2, got 1"},
  };
  TempDir dir;
  for (const auto& check : checks) {
    const std::string message = case_error(dir, std::string("\n") + check.yaml + "\n");
    EXPECT_CONTAINS(message, std::string("case.yaml:2: ") + check.message) << check.yaml;
  }
}

TEST(CaseLoader, WrongTypesNameTheExpectedType) {
  TempDir dir;
  EXPECT_CONTAINS(case_error(dir, "material:\n  density: 2400\n  young_modulus: abc\n"),
                  "case.yaml:3: material.young_modulus: expected a number in [1e+06, 1e+13] Pa (30 GPa is 30e9), got 'abc'");
  EXPECT_CONTAINS(case_error(dir, "specimen:\n  size: {x: 1}\n"),
                  "case.yaml:2: specimen.size: expected a list of 3 numbers in (0, 1000] m, got a map");
  EXPECT_CONTAINS(case_error(dir, "specimen:\n  size: [1, 2]\n"),
                  "specimen.size: expected a list of 3 numbers in (0, 1000] m, got a list of 2");
  EXPECT_CONTAINS(case_error(dir, "specimen:\n  size: [1, -2, 3]\n"),
                  "case.yaml:2: specimen.size[1]: expected a number in (0, 1000] m, got -2");
  EXPECT_CONTAINS(case_error(dir, "specimen:\n  size: [1, [2], 3]\n"),
                  "specimen.size[1]: expected a number in (0, 1000] m, got a list");
  EXPECT_CONTAINS(case_error(dir, "material:\n  young_modulus: [1]\n"),
                  "material.young_modulus: expected a number in [1e+06, 1e+13] Pa (30 GPa is 30e9), got a list");
  EXPECT_CONTAINS(case_error(dir, "material:\n  young_modulus:\n  density: 3\n"),
                  "case.yaml:2: material.young_modulus: expected a number in [1e+06, 1e+13] Pa (30 GPa is 30e9), got nothing");
  EXPECT_CONTAINS(case_error(dir, "material:\n  density: 2400\n  density: 2500\n"),
                  "case.yaml:3: material.density: given twice");
  EXPECT_CONTAINS(case_error(dir, "material:\n  young_modulus: .nan\n"),
                  "material.young_modulus: expected a number in [1e+06, 1e+13] Pa (30 GPa is 30e9), got '.nan'");
  EXPECT_CONTAINS(case_error(dir, "specimen: [1, 2]\n"), "case.yaml:1: specimen: expected a map, got a list");
  EXPECT_CONTAINS(case_error(dir, "\nmaterial: 3\n"), "case.yaml:2: material: expected a map, got '3'");
  EXPECT_CONTAINS(case_error(dir, "- a\n- b\n"), "case.yaml:1: expected a map of sections, got a list");
  EXPECT_CONTAINS(case_error(dir, "test:\n  type: {a: 1}\n"),
                  "test.type: expected one of compression|tension|elastic or a non-empty list of them, got a map");
}

TEST(CaseLoader, UnknownKeySuggestsTheNearest) {
  TempDir dir;
  EXPECT_CONTAINS(case_error(dir, "specimen:\n  shape: box\n  seed: 3\n  radius_ratoi: 3\n"),
                  "case.yaml:4: specimen.radius_ratoi: unknown key (did you mean 'radius_ratio'?)");
  EXPECT_CONTAINS(case_error(dir, "materail:\n  density: 2400\n"),
                  "case.yaml:1: materail: unknown key (did you mean 'material'?)");
  EXPECT_CONTAINS(case_error(dir, "material:\n  mtl:\n    beta: 5\n"),
                  "case.yaml:3: material.mtl.beta: unknown key (did you mean 'eta'?)");
  EXPECT_CONTAINS(case_error(dir, "test:\n  stop: {max_stain: 0.1}\n"),
                  "case.yaml:2: test.stop.max_stain: unknown key (did you mean 'max_strain'?)");
  // Nothing close: the valid keys are listed instead.
  EXPECT_CONTAINS(case_error(dir, "output:\n  frequency: 3\n"),
                  "case.yaml:2: output.frequency: unknown key (valid keys: vtk_every_strain, curve_every_strain, progress_every_seconds, checkpoint_every_seconds)");
  EXPECT_CONTAINS(case_error(dir, "specimen: {shape: boxx}\n"),
                  "specimen.shape: expected one of box|cylinder|mesh|packing, got 'boxx' (did you mean 'box'?)");
}

TEST(CaseLoader, EditDistance) {
  EXPECT_EQ(yaml::edit_distance("radius_ratoi", "radius_ratio"), 1);  // a swap is one edit
  EXPECT_EQ(yaml::edit_distance("seed", "seed"), 0);
  EXPECT_EQ(yaml::edit_distance("", "abc"), 3);
  EXPECT_EQ(yaml::edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(yaml::suggestion("youngs_modulus", {"density", "young_modulus"}), " (did you mean 'young_modulus'?)");
  EXPECT_EQ(yaml::suggestion("xyz", {"density", "young_modulus"}), "");
}

TEST(CaseLoader, FileErrors) {
  TempDir dir;
  const std::string missing = (dir.path() / "x.yaml").string();
  EXPECT_EQ(input_error([&] { load_case(missing); }),
            "cannot open case file '" + missing + "': No such file or directory");
  EXPECT_CONTAINS(input_error([&] { load_case(dir.path().string()); }), "cannot open case file");
  const std::string bad = dir.write("bad.yaml", "specimen:\n  shape: box\n  size: [1, 2\nmaterial: {}\n");
  const std::string message = input_error([&] { load_case(bad); });
  EXPECT_CONTAINS(message, bad + ":");
  EXPECT_CONTAINS(message, "malformed YAML: ");
  const std::string tabs = dir.write("tabs.yaml", "specimen:\n  shape: box\n   seed: 3\n");
  EXPECT_CONTAINS(input_error([&] { load_case(tabs); }), tabs + ":3: malformed YAML: ");
}

TEST(CaseLoader, OverridesReplaceAndCreate) {
  TempDir dir;
  const std::string file = dir.write("case.yaml", "material:\n  young_modulus: 30e9\nspecimen: {seed: 2}\n");
  const Case c = load_case(
      file, {"material.young_modulus=40e9", "material.mtl.enabled=false", "specimen.size=[1,2,3]",
             "test.type=[compression, tension]", "solver.verlet_skin = 0.3", "specimen.seed=5", "specimen.seed=6"});
  EXPECT_DOUBLE_EQ(c.material.young_modulus, 40e9);
  EXPECT_FALSE(c.material.mtl.enabled);
  EXPECT_DOUBLE_EQ(c.material.micro_macro.alpha, 4.24);  // the default follows the overridden MTL switch
  EXPECT_EQ(c.specimen.size, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(c.test.types, (std::vector<std::string>{"compression", "tension"}));
  EXPECT_DOUBLE_EQ(c.solver.verlet_skin, 0.3);
  EXPECT_EQ(c.specimen.seed, 6u);  // the last one wins
  const Case t = load_case(file, {"test.type=tension"});
  EXPECT_EQ(t.test.types, std::vector<std::string>{"tension"});
}

TEST(CaseLoader, BadOverridesAreReportedAsTheirSet) {
  TempDir dir;
  const std::string file = dir.write("case.yaml", "material:\n  young_modulus: 30e9\n  density: 3\n");
  auto error = [&](const std::string& set) { return input_error([&] { load_case(file, {set}); }); };
  EXPECT_EQ(error("specimen.radius_ratoi=3"),
            "--set specimen.radius_ratoi: specimen.radius_ratoi: unknown key (did you mean 'radius_ratio'?)");
  EXPECT_EQ(error("material.density=-1"), "--set material.density: material.density: expected a number in [100, 100000] kg/m^3, got -1");
  EXPECT_EQ(error("material.density=abc"),
            "--set material.density: material.density: expected a number in [100, 100000] kg/m^3, got 'abc'");
  EXPECT_CONTAINS(error("foo.bar=1"), "--set foo.bar: foo: unknown key");
  EXPECT_EQ(error("material"), "--set 'material': expected key.path=value");
  EXPECT_EQ(error("material..density=3"), "--set 'material..density=3': expected key.path=value");
  EXPECT_EQ(error("=3"), "--set '=3': expected key.path=value");
  EXPECT_CONTAINS(error("material.density.x=3"),
                  "--set material.density.x: cannot set a key inside 'material.density', which holds '3'");
  EXPECT_CONTAINS(error("specimen.size=[1,"), "--set specimen.size: malformed YAML value '[1,': ");
  EXPECT_EQ(error("material.mtl={enabled: true, bet_r: 3}"),
            "--set material.mtl: material.mtl.bet_r: unknown key (did you mean 'beta_r'?)");
  // An error in the file's own values still names the file, whatever was set elsewhere.
  EXPECT_CONTAINS(input_error([&] {
                    load_case(dir.write("nu.yaml", "material:\n  poisson_ratio: 0.5\n"), {"material.density=2400"});
                  }),
                  "nu.yaml:2: material.poisson_ratio:");
}

TEST(CaseLoader, FilePathIsRelativeToTheCaseFolder) {
  TempDir dir;
  dir.write("sub/spheres.csv", "x,y,z,r\n0,0,0,1\n");
  dir.write("data/part.msh", "");
  const std::string file = dir.write("sub/case.yaml", "specimen:\n  shape: packing\n  file: spheres.csv\n");
  EXPECT_EQ(load_case(file).specimen.file, (dir.path() / "sub" / "spheres.csv").string());

  const std::string up = dir.write("sub/up.yaml", "specimen: {shape: mesh, file: ../data/part.msh}\n");
  EXPECT_EQ(load_case(up).specimen.file, (dir.path() / "data" / "part.msh").string());

  const std::string absolute = (dir.path() / "data" / "part.msh").string();
  EXPECT_EQ(load_case(up, {"specimen.file=" + absolute}).specimen.file, absolute);

  // A box has no file: the key is refused, not ignored.
  EXPECT_CONTAINS(input_error([&] { load_case(file, {"specimen.shape=box"}); }),
                  "case.yaml:3: specimen.file: does not apply to shape box: remove the key");

  const std::string lost = dir.write("sub/lost.yaml", "specimen:\n  shape: packing\n  file: lost.csv\n");
  EXPECT_CONTAINS(input_error([&] { load_case(lost); }),
                  "lost.yaml:3: specimen.file: expected a CSV file of x,y,z,r, but '" +
                      (dir.path() / "sub" / "lost.csv").string() + "' is not a file");
}

}  // namespace
}  // namespace cdem
