// load_law_case: the law file of docs/design.md "Law file"; repeat blocks are expanded here.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "input/case.hpp"
#include "input/material_section.hpp"
#include "input/yaml_schema.hpp"

namespace cdem {

namespace {

using yaml::Range;

// An expanded path longer than this is surely a mistake (nested repeats), and would exhaust memory.
constexpr std::size_t max_segments = 1'000'000;
// law.csv takes a row per increment, about 200 bytes: 1e7 increments are 2 GB of CSV.
constexpr std::uint64_t max_increments = 10'000'000;
// A segment moves b by at most this many times the pair's contact distance, and turns a sphere by at
// most this many radians: far beyond any law study, and far below an overflow.
constexpr double max_travel = 1e4, max_turn = 100;
// Repeat blocks nested deeper than this are a mistake too, or a YAML alias of an enclosing path,
// which would otherwise recurse until the stack overflows.
constexpr int max_nesting = 32;

struct Expansion {
  std::vector<LawSegment> segments;
  std::uint64_t increments = 0;
};

void read_pair(yaml::Map m, LawCase& law) {
  m.get("radius_a", law.radius_a, Range::gt(0));
  m.get("radius_b", law.radius_b, Range::gt(0));
  m.get("gap", law.gap);
  m.get("link", law.link);
  m.done();
  const double min_gap = -std::min(law.radius_a, law.radius_b);
  if (!(law.gap > min_gap))
    m.fail("gap", fmt::format("expected a number > -min(radius_a, radius_b) = {:g}, got {:g}", min_gap, law.gap));
}

// Appends the segments of `list` (a sequence at key path `path`, inside `depth` repeat blocks) to
// `out`, repeats expanded in order. `held`: the segments the enclosing blocks have expanded so far,
// which count against max_segments too: YAML aliases can make every level repeat a long body, and
// each level's partial path would otherwise be its own million segments.
void expand(const yaml::Document& doc, const YAML::Node& list, const std::string& path, const LawCase& law,
            Expansion& out, int depth = 0, std::size_t held = 0) {
  if (list.size() == 0) doc.fail(yaml::mark_of(list), path, "expected a non-empty list of segments, got an empty list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    yaml::Map seg(doc, item, fmt::format("{}[{}]", path, i), yaml::mark_of(list));
    if (!seg.has("repeat") && !seg.has("path")) {
      LawSegment s;
      const double reach = max_travel * (law.radius_a + law.radius_b);
      seg.get("translate_b", s.translate_b, Range::in("[]", -reach, reach).in_units("m (1e4 contact distances)"));
      const Range turn = Range::in("[]", -max_turn, max_turn).in_units("rad");
      seg.get("rotate_a", s.rotate_a, turn);
      seg.get("rotate_b", s.rotate_b, turn);
      const bool has_steps = seg.get("steps", s.steps, Range::in("[]", 1, static_cast<double>(max_increments)));
      seg.done();  // a misspelt key before the "missing" it causes
      if (!has_steps) seg.fail("steps", "missing: expected an integer >= 1");
      if (out.increments + static_cast<std::uint64_t>(s.steps) > max_increments)
        seg.fail("steps", fmt::format("the path would take more than {} increments (law.csv has a row each)",
                                      max_increments));
      out.increments += static_cast<std::uint64_t>(s.steps);
      out.segments.push_back(s);
      continue;
    }
    for (const char* motion : {"translate_b", "rotate_a", "rotate_b", "steps"})
      if (seg.has(motion))
        seg.fail(motion,
                 "not allowed beside repeat (a segment is either {translate_b, rotate_a, rotate_b, steps} "
                 "or {repeat, path})");
    int times = 1;
    const bool has_repeat = seg.get("repeat", times, Range::ge(1));
    const YAML::Node body_list = seg.list("path");
    seg.done();
    if (!has_repeat) seg.fail("repeat", "missing: a block with a path needs repeat: K");
    if (!body_list.IsDefined()) seg.fail("path", "missing: expected the list of segments to repeat");
    if (depth + 1 > max_nesting)
      seg.fail("path", fmt::format("repeat blocks nested more than {} deep (or an alias of an enclosing path)",
                                   max_nesting));
    Expansion body;
    expand(doc, body_list, seg.path_of("path"), law, body, depth + 1, held + out.segments.size());
    const auto k = static_cast<std::uint64_t>(times);
    const std::size_t used = held + out.segments.size();
    const std::size_t room = used < max_segments ? max_segments - used : 0;
    if (body.segments.size() > room / k)
      seg.fail("repeat", fmt::format("the path expands to more than {} segments", max_segments));
    if (body.increments * k > max_increments - out.increments)
      seg.fail("repeat", fmt::format("the path would take more than {} increments (law.csv has a row each)",
                                     max_increments));
    out.increments += body.increments * k;
    for (std::uint64_t n = 0; n < k; ++n) out.segments.insert(out.segments.end(), body.segments.begin(), body.segments.end());
  }
}

}  // namespace

LawCase load_law_case(const std::string& path, const std::vector<std::string>& overrides) {
  const yaml::Document doc(path, "law", overrides);
  yaml::Map root = doc.root();
  yaml::Map pair = root.section("pair");
  yaml::Map material = root.section("material");
  const YAML::Node segments = root.list("path");
  root.done();

  LawCase law;
  law.file = path;
  read_pair(pair, law);
  law.material = read_material(material);
  if (!segments.IsDefined()) root.fail("path", "missing: expected a non-empty list of segments");
  Expansion e;
  expand(doc, segments, "path", law, e);
  law.path = std::move(e.segments);
  return law;
}

}  // namespace cdem
