// load_law_case (docs/design.md "Law file"): the pair, the shared material section, the path with its
// repeat blocks expanded in order, and the file:line:key messages.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "input/case.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::input_error;
using test::TempDir;

std::string law_error(const TempDir& dir, const std::string& text, const std::vector<std::string>& sets = {}) {
  const std::string file = dir.write("law.yaml", text);
  return input_error([&] { load_law_case(file, sets); });
}

TEST(LawLoader, DefaultsWithAOneSegmentPath) {
  TempDir dir;
  const std::string file = dir.write("law.yaml", "path:\n  - {translate_b: [1.0e-5, 0, 0], steps: 10}\n");
  const LawCase law = load_law_case(file);
  const LawCase d;
  EXPECT_EQ(law.file, file);
  EXPECT_DOUBLE_EQ(law.radius_a, d.radius_a);
  EXPECT_DOUBLE_EQ(law.radius_b, d.radius_b);
  EXPECT_DOUBLE_EQ(law.gap, 0);
  EXPECT_EQ(law.link, LawLink::cohesive);
  EXPECT_DOUBLE_EQ(law.material.young_modulus, d.material.young_modulus);
  EXPECT_DOUBLE_EQ(law.material.micro_macro.alpha, 4.4);
  ASSERT_EQ(law.path.size(), 1u);
  EXPECT_EQ(law.path[0].translate_b, Vec3(1.0e-5, 0, 0));
  EXPECT_EQ(law.path[0].rotate_a, Vec3());
  EXPECT_EQ(law.path[0].rotate_b, Vec3());
  EXPECT_EQ(law.path[0].steps, 10);
}

TEST(LawLoader, ReadsTheDesignExample) {
  TempDir dir;
  const std::string file = dir.write("law.yaml", R"(
pair: {radius_a: 0.006, radius_b: 0.004, gap: 2.0e-4, link: contact}
material: {young_modulus: 20e9, mtl: {enabled: false, frame: paper_literal}}
path:
  - {translate_b: [2.0e-5, 0, 0], steps: 2000}     # opening
  - {translate_b: [0, 1.0e-5, 0], steps: 1000}     # sliding
  - {rotate_a: [0, 0, 1.0e-3], steps: 1000}        # rolling
  - repeat: 3
    path:
      - {rotate_b: [0, 0, 2.0e-3], steps: 500}
      - {rotate_b: [0, 0, -2.0e-3], steps: 500}
  - {translate_b: [1, 2, 3], rotate_a: [4, 5, 6], rotate_b: [7, 8, 9], steps: 1e3}
)");
  const LawCase law = load_law_case(file);
  EXPECT_DOUBLE_EQ(law.radius_a, 0.006);
  EXPECT_DOUBLE_EQ(law.radius_b, 0.004);
  EXPECT_DOUBLE_EQ(law.gap, 2.0e-4);
  EXPECT_EQ(law.link, LawLink::contact);
  EXPECT_DOUBLE_EQ(law.material.young_modulus, 20e9);
  EXPECT_FALSE(law.material.mtl.enabled);
  EXPECT_EQ(law.material.mtl.frame, RollingFrame::paper_literal);
  EXPECT_DOUBLE_EQ(law.material.micro_macro.alpha, 4.24);

  ASSERT_EQ(law.path.size(), 3u + 3u * 2u + 1u);
  EXPECT_EQ(law.path[0].translate_b, Vec3(2.0e-5, 0, 0));
  EXPECT_EQ(law.path[0].steps, 2000);
  EXPECT_EQ(law.path[1].translate_b, Vec3(0, 1.0e-5, 0));
  EXPECT_EQ(law.path[2].rotate_a, Vec3(0, 0, 1.0e-3));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(law.path[3 + 2 * k].rotate_b, Vec3(0, 0, 2.0e-3)) << k;
    EXPECT_EQ(law.path[4 + 2 * k].rotate_b, Vec3(0, 0, -2.0e-3)) << k;
    EXPECT_EQ(law.path[3 + 2 * k].steps, 500);
  }
  const LawSegment& all = law.path.back();
  EXPECT_EQ(all.translate_b, Vec3(1, 2, 3));
  EXPECT_EQ(all.rotate_a, Vec3(4, 5, 6));
  EXPECT_EQ(all.rotate_b, Vec3(7, 8, 9));
  EXPECT_EQ(all.steps, 1000);
}

TEST(LawLoader, NestedRepeatsExpandInOrder) {
  TempDir dir;
  const LawCase law = load_law_case(dir.write("law.yaml", R"(
path:
  - repeat: 2
    path:
      - {translate_b: [1, 0, 0], steps: 1}
      - repeat: 3
        path:
          - {translate_b: [0, 1, 0], steps: 2}
      - {steps: 3}
  - {translate_b: [0, 0, 1], steps: 4}
)"));
  const std::vector<int> steps = {1, 2, 2, 2, 3, 1, 2, 2, 2, 3, 4};
  ASSERT_EQ(law.path.size(), steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) EXPECT_EQ(law.path[i].steps, steps[i]) << i;
  EXPECT_EQ(law.path[5].translate_b, Vec3(1, 0, 0));
  EXPECT_EQ(law.path[6].translate_b, Vec3(0, 1, 0));
  EXPECT_EQ(law.path[4].translate_b, Vec3());  // a hold: steps without motion
}

TEST(LawLoader, PathErrors) {
  TempDir dir;
  EXPECT_CONTAINS(law_error(dir, "pair: {link: cohesive}\n"),
                  "law.yaml:1: path: missing: expected a non-empty list of segments");
  EXPECT_CONTAINS(law_error(dir, "\npath: []\n"),
                  "law.yaml:2: path: expected a non-empty list of segments, got an empty list");
  EXPECT_CONTAINS(law_error(dir, "path: {steps: 3}\n"), "law.yaml:1: path: expected a list, got a map");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {steps: 1}\n  - {translate_b: [1, 0, 0]}\n"),
                  "law.yaml:3: path[1].steps: missing: expected an integer >= 1");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {steps: 0}\n"),
                  "law.yaml:2: path[0].steps: expected an integer in [1, 1e+07], got 0");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {steps: 2.5}\n"), "path[0].steps: expected an integer in [1, 1e+07], got '2.5'");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {steps: many}\n"), "path[0].steps: expected an integer in [1, 1e+07], got 'many'");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {translate_b: [1, 0], steps: 1}\n"),
                  "law.yaml:2: path[0].translate_b: expected a list of 3 numbers in [-120, 120] m (1e4 contact distances), got a list of 2");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {rotate_a: {z: 1}, steps: 1}\n"),
                  "path[0].rotate_a: expected a list of 3 numbers in [-100, 100] rad, got a map");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {rotate_b: [0, x, 0], steps: 1}\n"),
                  "path[0].rotate_b[1]: expected a number in [-100, 100] rad, got 'x'");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - 3\n"), "law.yaml:2: path[0]: expected a map, got '3'");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {translate_b: [1, 0, 0], stpes: 1}\n"),
                  "law.yaml:2: path[0].stpes: unknown key (did you mean 'steps'?)");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - repeat: 2\n    steps: 3\n    path: [{steps: 1}]\n"),
                  "law.yaml:3: path[0].steps: not allowed beside repeat");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - repeat: 2\n"),
                  "path[0].path: missing: expected the list of segments to repeat");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - path: [{steps: 1}]\n"), "path[0].repeat: missing");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {repeat: 0, path: [{steps: 1}]}\n"),
                  "path[0].repeat: expected an integer >= 1, got 0");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - repeat: 2\n    path: []\n"),
                  "law.yaml:3: path[0].path: expected a non-empty list of segments, got an empty list");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - repeat: 2\n    path:\n      - {steps: 1}\n      - {steps: -1}\n"),
                  "law.yaml:5: path[0].path[1].steps: expected an integer in [1, 1e+07], got -1");
  EXPECT_CONTAINS(
      law_error(dir, "path:\n  - repeat: 100000\n    path:\n      - repeat: 100000\n        path: [{steps: 1}]\n"),
      "law.yaml:2: path[0].repeat: the path expands to more than 1000000 segments");
  // law.csv has a row per increment: a path that would fill the disk is refused before it starts.
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {steps: 2000000000}\n"),
                  "law.yaml:2: path[0].steps: expected an integer in [1, 1e+07], got 2000000000");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - repeat: 1000000\n    path: [{steps: 1000}]\n"),
                  "law.yaml:2: path[0].repeat: the path would take more than 10000000 increments");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {steps: 6000000}\n  - {steps: 6000000}\n"),
                  "law.yaml:3: path[1].steps: the path would take more than 10000000 increments");
  EXPECT_CONTAINS(law_error(dir, "path:\n  - {translate_b: [1e308, 0, 0], steps: 1}\n"),
                  "path[0].translate_b[0]: expected a number in [-120, 120] m (1e4 contact distances), got 1e308");
}

// Found while writing the fuzz harness (tests/fuzz/fuzz_law.cpp), which confirmed it: a path that
// is an alias of an enclosing one recursed until the stack overflowed.
TEST(LawLoader, RefusesAPathNestedInItself) {
  TempDir dir;
  EXPECT_CONTAINS(law_error(dir, "path: &p\n  - repeat: 2\n    path: *p\n"),
                  "repeat blocks nested more than 32 deep (or an alias of an enclosing path)");
}

// Aliases let every level of nesting repeat a long body: the segments the enclosing levels have
// already expanded count against the limit, so that such a path is refused before each level holds
// its own near-million segments (seconds and gigabytes with a dozen levels).
TEST(LawLoader, CountsTheEnclosingLevelsSegmentsAgainstTheLimit) {
  TempDir dir;
  const std::string text =
      "path:\n"
      "  - repeat: 1\n"
      "    path: &half [{repeat: 600000, path: [{steps: 1}]}]\n"
      "  - repeat: 1\n"
      "    path: [{repeat: 1, path: *half}]\n";
  EXPECT_CONTAINS(law_error(dir, text),
                  "law.yaml:3: path[1].path[0].path[0].repeat: the path expands to more than 1000000 segments");
}

TEST(LawLoader, PairAndMaterialErrors) {
  TempDir dir;
  const std::string path = "path: [{steps: 1}]\n";
  EXPECT_CONTAINS(law_error(dir, "pair:\n  radius_a: 0.006\n  radius_b: 0.004\n  gap: -0.005\n" + path),
                  "law.yaml:4: pair.gap: expected a number > -min(radius_a, radius_b) = -0.004, got -0.005");
  EXPECT_CONTAINS(law_error(dir, "pair:\n  radius_a: 0\n" + path),
                  "law.yaml:2: pair.radius_a: expected a number > 0, got 0");
  EXPECT_CONTAINS(law_error(dir, "pair:\n  radius_b: -1\n" + path), "pair.radius_b: expected a number > 0, got -1");
  EXPECT_CONTAINS(law_error(dir, "pair:\n  link: contakt\n" + path),
                  "law.yaml:2: pair.link: expected one of cohesive|contact, got 'contakt' (did you mean 'contact'?)");
  EXPECT_CONTAINS(law_error(dir, "pair:\n  radius: 1\n" + path),
                  "law.yaml:2: pair.radius: unknown key (did you mean 'radius_a'?)");
  EXPECT_CONTAINS(law_error(dir, "material:\n  poisson_ratio: 0.3\n" + path),
                  "law.yaml:2: material.poisson_ratio: expected a number in [0, 1/alpha = 0.2273)");
  EXPECT_CONTAINS(law_error(dir, "material:\n  densty: 2400\n" + path),
                  "law.yaml:2: material.densty: unknown key (did you mean 'density'?)");
  EXPECT_CONTAINS(law_error(dir, path + "targets: {young_modulus: 3}\n"), "law.yaml:2: targets: unknown key");
  const std::string missing = (dir.path() / "none.yaml").string();
  EXPECT_EQ(input_error([&] { load_law_case(missing); }),
            "cannot open law file '" + missing + "': No such file or directory");
  EXPECT_CONTAINS(law_error(dir, "path: [{steps: 1}\n"), "law.yaml:");
  EXPECT_CONTAINS(law_error(dir, "path: [{steps: 1}\n"), "malformed YAML");
}

TEST(LawLoader, Overrides) {
  TempDir dir;
  const std::string file =
      dir.write("law.yaml", "pair: {link: cohesive}\npath:\n  - {translate_b: [1, 0, 0], steps: 2}\n");
  const LawCase law = load_law_case(file, {"pair.link=contact", "pair.gap=1e-4", "material.mtl.enabled=false"});
  EXPECT_EQ(law.link, LawLink::contact);
  EXPECT_DOUBLE_EQ(law.gap, 1e-4);
  EXPECT_DOUBLE_EQ(law.material.micro_macro.alpha, 4.24);

  const LawCase other = load_law_case(file, {"path=[{rotate_a: [0, 0, 1], steps: 3}, {steps: 4}]"});
  ASSERT_EQ(other.path.size(), 2u);
  EXPECT_EQ(other.path[0].rotate_a, Vec3(0, 0, 1));
  EXPECT_EQ(other.path[1].steps, 4);

  EXPECT_EQ(input_error([&] { load_law_case(file, {"path=[{translate_b: [1, 0, 0]}]"}); }),
            "--set path: path[0].steps: missing: expected an integer >= 1");
  EXPECT_EQ(input_error([&] { load_law_case(file, {"pair.lnk=contact"}); }),
            "--set pair.lnk: pair.lnk: unknown key (did you mean 'link'?)");
  EXPECT_EQ(input_error([&] { load_law_case(file, {"pair.link"}); }), "--set 'pair.link': expected key.path=value");
}

}  // namespace
}  // namespace cdem
