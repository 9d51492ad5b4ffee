// Small generic helpers for the YAML input files (docs/design.md "Case file", "Law file"): reading typed
// values with their line numbers, unknown-key detection with the nearest valid key suggested, and
// the --set overrides. Every failure is an InputError naming the file (or the --set that made the
// value), the line, the full key path and what was expected.
#pragma once
#include <array>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/enum_names.hpp"
#include "core/vec3.hpp"

namespace cdem::yaml {

// An allowed interval of a number; describe() gives the text of "expected a number <describe()>".
struct Range {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  double lo = -inf, hi = inf;
  bool lo_closed = false, hi_closed = false;
  const char* unit = nullptr;  // said after the interval: the unit, and how to convert to it

  static Range any() { return {}; }
  static Range gt(double x) { return {x, inf, false, false}; }
  static Range ge(double x) { return {x, inf, true, false}; }
  // brackets: "[]", "[)", "(]" or "()", as in the interval's usual notation.
  static Range in(std::string_view brackets, double lo, double hi);

  Range in_units(const char* u) const {
    Range r = *this;
    r.unit = u;
    return r;
  }

  bool contains(double v) const;
  std::string describe() const;  // "> 0", ">= 1", "in [0, 90)", "in [1e+06, 1e+13] Pa", "" for any()
};

// Edit distance (Levenshtein, with a swap of two neighbours counting as one edit).
int edit_distance(std::string_view a, std::string_view b);
// " (did you mean 'x'?)" when a candidate is close to `key`, else " (valid keys: a, b, c)".
std::string suggestion(std::string_view key, const std::vector<std::string>& candidates);

class Map;

// One parsed input file, with the --set overrides applied to its tree.
class Document {
 public:
  // Reads and parses `path`; `kind` names the file in messages ("case" gives "cannot open case
  // file ..."). Each override is "key.path=value", value parsed as YAML; it creates or replaces that
  // key before anything is read, so it is checked exactly like the file's own values.
  Document(const std::string& path, std::string_view kind, const std::vector<std::string>& overrides);

  Map root() const;
  const std::string& file() const { return file_; }
  const YAML::Node& tree() const { return root_; }  // the parsed file with the overrides applied

  // Throws InputError "<where>: <key_path>: <what>"; where is "--set a.b.c" when key_path lies in
  // what an override wrote, else "file:line" from `at` (or the file alone when `at` has no line).
  [[noreturn]] void fail(const YAML::Mark& at, const std::string& key_path, std::string_view what) const;

  // Where the value at `key_path` (a.b.c) came from: "--set a.b.c", "file:line", or the file alone
  // when the key is absent (its default was used). For messages of later stages.
  std::string origin(const std::string& key_path) const;

 private:
  struct Override {
    std::string key_path;  // a.b.c
    std::string label;     // "--set a.b.c"
  };
  void apply_override(const std::string& text);
  const Override* override_for(const std::string& key_path) const;

  std::string file_;
  YAML::Node root_;
  std::vector<Override> written_;  // every key an override created or replaced, latest last
};

// A map node at a key path ("" for the root). Each read marks its key as known; done() reports
// the first key that no read asked for. A missing key leaves the output untouched (the default).
class Map {
 public:
  // node: a map, or null or absent (an empty map); `where` locates it when it is absent.
  Map(const Document& doc, const YAML::Node& node, std::string path, const YAML::Mark& where);

  const std::string& path() const { return path_; }
  std::string path_of(std::string_view key) const;
  const YAML::Mark& mark() const { return mark_; }
  const Document& doc() const { return *doc_; }
  bool has(const char* key) const;  // present and not null; does not mark it known

  // The raw value (IsDefined() false when absent); marks the key known.
  YAML::Node value(const char* key);
  Map section(const char* key);      // a nested map; absent or null gives an empty one
  YAML::Node list(const char* key);  // a sequence, or an absent node; anything else fails

  bool get(const char* key, double& out, const Range& range = Range::any());
  bool get(const char* key, std::optional<double>& out, const Range& range = Range::any());  // null: unset
  bool get(const char* key, bool& out);
  bool get(const char* key, std::uint64_t& out);
  bool get(const char* key, int& out, const Range& range = Range::any());
  bool get(const char* key, std::array<double, 3>& out, const Range& range = Range::any());
  bool get(const char* key, std::array<double, 2>& out, const Range& range = Range::any());
  bool get(const char* key, std::vector<double>& out, const Range& range = Range::any());  // a non-empty list
  bool get(const char* key, Vec3& out, const Range& range = Range::any());
  // A string; when `choices` is not empty it must be one of them.
  bool get(const char* key, std::string& out, std::initializer_list<std::string_view> choices = {});
  bool get(const char* key, std::string& out, std::span<const std::string_view> choices);
  // An enumeration, by its names (core/enum_names.hpp).
  template <NamedEnum E>
  bool get(const char* key, E& out) {
    std::string w;
    if (!get(key, w, std::span<const std::string_view>(EnumNames<E>::names))) return false;
    out = *enum_from_name<E>(w);
    return true;
  }
  // One word or a non-empty list of distinct words, each one of `choices`.
  bool get(const char* key, std::vector<std::string>& out, std::initializer_list<std::string_view> choices);

  // Fails at `key` (its value's line, or this map's line when it is absent).
  [[noreturn]] void fail(const char* key, std::string_view what) const;
  // Fails if the map holds a key that no read asked for (nearest known key suggested), or one
  // key twice.
  void done() const;

 private:
  bool get_numbers(const char* key, std::span<double> out, const Range& range);  // a list of exactly out.size()
  YAML::Mark where(const YAML::Node& v) const;  // v's line, or this map's when v is null
  YAML::Mark where(const char* key) const;      // the value's line, or the key's when it is null
  double number(const YAML::Node& v, const std::string& path, const Range& range, const YAML::Mark& at) const;
  std::string word(const YAML::Node& v, const std::string& path, std::span<const std::string_view> choices,
                   const YAML::Mark& at) const;

  const Document* doc_;
  YAML::Node node_;  // always a map
  std::string path_;
  YAML::Mark mark_;
  std::vector<std::string> known_;
};

// "'abc'", "a list", "a map" or "nothing": what a node holds, for "got ..." in messages.
std::string describe(const YAML::Node& v);
// A node's mark; the null mark (line -1) for an absent node.
YAML::Mark mark_of(const YAML::Node& v);

}  // namespace cdem::yaml
