#include "input/yaml_schema.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/read_file.hpp"

namespace cdem::yaml {

namespace {

// The node at `key` of a map, without inserting anything (an absent key gives an invalid node).
YAML::Node lookup(const YAML::Node& map, const std::string& key) { return std::as_const(map)[key]; }

bool present(const YAML::Node& v) { return v.IsDefined() && !v.IsNull(); }

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

// A scalar's text without one leading '+' (std::from_chars does not take it).
std::string_view unsigned_text(const std::string& s) {
  std::string_view t = trim(s);
  if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
  return t;
}

template <class T>
bool parse_whole(std::string_view t, T& out) {
  if (t.empty()) return false;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc{} && end == t.data() + t.size();
}

bool parse_double(const YAML::Node& v, double& out) {
  return v.IsScalar() && parse_whole(unsigned_text(v.Scalar()), out) && std::isfinite(out);
}

std::string join(std::span<const std::string_view> words, std::string_view sep) {
  std::string s;
  for (const auto w : words) {
    if (!s.empty()) s += sep;
    s += w;
  }
  return s;
}

}  // namespace

// ---- Range ----------------------------------------------------------------------------------

Range Range::in(std::string_view brackets, double lo, double hi) {
  return {lo, hi, brackets.size() == 2 && brackets[0] == '[', brackets.size() == 2 && brackets[1] == ']'};
}

bool Range::contains(double v) const {
  const bool above = lo_closed ? v >= lo : v > lo;
  const bool below = hi_closed ? v <= hi : v < hi;
  return above && below;
}

std::string Range::describe() const {
  const bool no_lo = std::isinf(lo), no_hi = std::isinf(hi);
  std::string text;
  if (no_lo && no_hi) return "";
  if (no_hi) text = fmt::format("{} {:g}", lo_closed ? ">=" : ">", lo);
  else if (no_lo) text = fmt::format("{} {:g}", hi_closed ? "<=" : "<", hi);
  else text = fmt::format("in {}{:g}, {:g}{}", lo_closed ? '[' : '(', lo, hi, hi_closed ? ']' : ')');
  if (unit != nullptr) text.append(" ").append(unit);
  return text;
}

// ---- Suggestions ----------------------------------------------------------------------------

int edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment: three rows of the dynamic-programming table.
  const std::size_t n = b.size();
  std::vector<int> before(n + 1), prev(n + 1), cur(n + 1);
  for (std::size_t j = 0; j <= n; ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= n; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[n];
}

std::string suggestion(std::string_view key, const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  int best_distance = 0;
  for (const auto& c : candidates) {
    const int d = edit_distance(key, c);
    if (best == nullptr || d < best_distance) {
      best = &c;
      best_distance = d;
    }
  }
  const int close = std::max(2, static_cast<int>(key.size()) / 3);
  if (best == nullptr || best_distance > close || best_distance >= static_cast<int>(key.size())) return "";
  return fmt::format(" (did you mean '{}'?)", *best);
}

std::string describe(const YAML::Node& v) {
  if (!v.IsDefined() || v.IsNull()) return "nothing";
  if (v.IsScalar()) return fmt::format("'{}'", v.Scalar());
  if (v.IsSequence()) return v.size() == 0 ? "an empty list" : "a list";
  return "a map";
}

YAML::Mark mark_of(const YAML::Node& v) { return v.IsDefined() ? v.Mark() : YAML::Mark::null_mark(); }

// ---- Document -------------------------------------------------------------------------------

Document::Document(const std::string& path, std::string_view kind, const std::vector<std::string>& overrides)
    : file_(path) {
  std::string text;
  if (const std::string why = try_read_file(path, text); !why.empty())
    throw InputError(fmt::format("cannot open {} file '{}': {}", kind, path, why));
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}: malformed YAML: {}", path, e.mark.line + 1, e.msg));
  }
  if (!present(root_)) {
    root_ = YAML::Node(YAML::NodeType::Map);
  } else if (!root_.IsMap()) {
    fail(root_.Mark(), "", fmt::format("expected a map of sections, got {}", describe(root_)));
  }
  for (const auto& o : overrides) apply_override(o);
}

Map Document::root() const { return Map(*this, root_, "", mark_of(root_)); }

void Document::apply_override(const std::string& text) {
  const auto eq = text.find('=');
  const std::string key_path(trim(std::string_view(text).substr(0, eq == std::string::npos ? 0 : eq)));
  std::vector<std::string> keys;
  for (std::size_t start = 0; eq != std::string::npos && start <= key_path.size();) {
    const auto dot = std::min(key_path.find('.', start), key_path.size());
    keys.emplace_back(trim(std::string_view(key_path).substr(start, dot - start)));
    start = dot + 1;
  }
  if (eq == std::string::npos || std::any_of(keys.begin(), keys.end(), [](const auto& k) { return k.empty(); }))
    throw InputError(fmt::format("--set '{}': expected key.path=value", text));

  const std::string label = "--set " + key_path;
  const std::string value_text = text.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}: malformed YAML value '{}': {}", label, value_text, e.msg));
  }

  YAML::Node cur = root_;
  std::string path;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    path += (i == 0 ? "" : ".") + keys[i];
    const YAML::Node found = lookup(cur, keys[i]);
    if (!present(found)) {
      cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
      written_.push_back({path, label});
    } else if (!found.IsMap()) {
      throw InputError(
          fmt::format("{}: cannot set a key inside '{}', which holds {}, not a map", label, path, describe(found)));
    }
    cur.reset(lookup(cur, keys[i]));
  }
  cur[keys.back()] = value;
  written_.push_back({key_path, label});
}

const Document::Override* Document::override_for(const std::string& key_path) const {
  for (auto it = written_.rbegin(); it != written_.rend(); ++it) {
    const std::string& p = it->key_path;
    if (key_path == p) return &*it;
    if (key_path.size() > p.size() && key_path.compare(0, p.size(), p) == 0 &&
        (key_path[p.size()] == '.' || key_path[p.size()] == '['))
      return &*it;
  }
  return nullptr;
}

void Document::fail(const YAML::Mark& at, const std::string& key_path, std::string_view what) const {
  std::string where;
  if (const Override* o = override_for(key_path)) {
    where = o->label;
  } else if (at.line >= 0) {
    where = fmt::format("{}:{}", file_, at.line + 1);
  } else {
    where = file_;
  }
  throw InputError(key_path.empty() ? fmt::format("{}: {}", where, what)
                                    : fmt::format("{}: {}: {}", where, key_path, what));
}

std::string Document::origin(const std::string& key_path) const {
  if (const Override* o = override_for(key_path)) return o->label;
  YAML::Node cur = root_;
  for (std::size_t start = 0; start <= key_path.size();) {
    const auto dot = std::min(key_path.find('.', start), key_path.size());
    if (!cur.IsMap()) return file_;
    const YAML::Node next = lookup(cur, key_path.substr(start, dot - start));
    if (!next.IsDefined()) return file_;
    cur.reset(next);
    start = dot + 1;
  }
  const YAML::Mark at = cur.Mark();
  return at.line >= 0 ? fmt::format("{}:{}", file_, at.line + 1) : file_;
}

// ---- Map ------------------------------------------------------------------------------------

Map::Map(const Document& doc, const YAML::Node& node, std::string path, const YAML::Mark& where)
    : doc_(&doc), node_(YAML::NodeType::Map), path_(std::move(path)), mark_(where) {
  if (!present(node)) return;
  if (!node.IsMap()) doc.fail(node.Mark(), path_, fmt::format("expected a map, got {}", describe(node)));
  node_.reset(node);
  mark_ = node.Mark();
}

std::string Map::path_of(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

bool Map::has(const char* key) const { return present(lookup(node_, key)); }

YAML::Node Map::value(const char* key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  return lookup(node_, key);
}

Map Map::section(const char* key) { return Map(*doc_, value(key), path_of(key), mark_); }

YAML::Node Map::list(const char* key) {
  YAML::Node v = value(key);
  if (v.IsDefined() && !v.IsSequence()) fail(key, fmt::format("expected a list, got {}", describe(v)));
  return v;
}

YAML::Mark Map::where(const YAML::Node& v) const {
  const YAML::Mark at = present(v) ? v.Mark() : YAML::Mark::null_mark();
  return at.line >= 0 ? at : mark_;
}

YAML::Mark Map::where(const char* key) const {
  const YAML::Node v = lookup(node_, key);
  if (present(v) && v.Mark().line >= 0) return v.Mark();
  for (const auto& kv : node_)  // a null value's mark is at the next token: take the key's line
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.first.Mark();
  return mark_;
}

void Map::fail(const char* key, std::string_view what) const { doc_->fail(where(key), path_of(key), what); }

void Map::done() const {
  std::vector<std::string> seen;
  for (const auto& kv : node_) {
    const YAML::Node& key = kv.first;
    if (!key.IsScalar()) doc_->fail(key.Mark(), path_, fmt::format("expected a key name, got {}", describe(key)));
    const std::string& name = key.Scalar();
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) doc_->fail(key.Mark(), path_of(name), "given twice");
    seen.push_back(name);
    if (std::find(known_.begin(), known_.end(), name) != known_.end()) continue;
    std::string hint = suggestion(name, known_);
    if (hint.empty()) {
      for (const auto& k : known_) hint += (hint.empty() ? " (valid keys: " : ", ") + k;
      hint += hint.empty() ? " (no keys are allowed here)" : ")";
    }
    doc_->fail(key.Mark(), path_of(name), "unknown key" + hint);
  }
}

double Map::number(const YAML::Node& v, const std::string& path, const Range& range, const YAML::Mark& at) const {
  const std::string limits = range.describe();
  const std::string expected = limits.empty() ? "a number" : "a number " + limits;
  double x = 0;
  if (!parse_double(v, x)) doc_->fail(at, path, fmt::format("expected {}, got {}", expected, describe(v)));
  if (!range.contains(x)) doc_->fail(at, path, fmt::format("expected {}, got {}", expected, v.Scalar()));
  return x;
}

std::string Map::word(const YAML::Node& v, const std::string& path, std::span<const std::string_view> choices,
                      const YAML::Mark& at) const {
  const std::string expected = choices.size() == 0 ? "a string" : "one of " + join(choices, "|");
  if (!present(v) || !v.IsScalar()) doc_->fail(at, path, fmt::format("expected {}, got {}", expected, describe(v)));
  const std::string& s = v.Scalar();
  if (choices.size() != 0 && std::find(choices.begin(), choices.end(), s) == choices.end()) {
    const std::vector<std::string> options(choices.begin(), choices.end());
    doc_->fail(at, path, fmt::format("expected {}, got '{}'{}", expected, s, suggestion(s, options)));
  }
  return s;
}

bool Map::get(const char* key, double& out, const Range& range) {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return false;
  out = number(v, path_of(key), range, where(key));
  return true;
}

bool Map::get(const char* key, std::optional<double>& out, const Range& range) {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return false;
  out = v.IsNull() ? std::nullopt : std::optional<double>(number(v, path_of(key), range, where(key)));
  return true;
}

bool Map::get(const char* key, bool& out) {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return false;
  if (!v.IsScalar() || !YAML::convert<bool>::decode(v, out))
    fail(key, fmt::format("expected true or false, got {}", describe(v)));
  return true;
}

bool Map::get(const char* key, std::uint64_t& out) {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return false;
  if (!v.IsScalar() || !parse_whole(unsigned_text(v.Scalar()), out))
    fail(key, fmt::format("expected a non-negative integer, got {}", describe(v)));
  return true;
}

bool Map::get(const char* key, int& out, const Range& range) {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return false;
  const std::string limits = range.describe();
  const std::string expected = limits.empty() ? "an integer" : "an integer " + limits;
  long long n = 0;
  double x = 0;
  bool ok = v.IsScalar() && parse_whole(unsigned_text(v.Scalar()), n);
  if (!ok && parse_double(v, x) && x == std::floor(x) && std::abs(x) < 1e15) {  // "1e3"
    n = static_cast<long long>(x);
    ok = true;
  }
  if (!ok) fail(key, fmt::format("expected {}, got {}", expected, describe(v)));
  if (n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max() ||
      !range.contains(static_cast<double>(n)))
    fail(key, fmt::format("expected {}, got {}", expected, v.Scalar()));
  out = static_cast<int>(n);
  return true;
}

bool Map::get_numbers(const char* key, std::span<double> out, const Range& range) {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return false;
  const std::string limits = range.describe();
  if (!v.IsSequence() || v.size() != out.size())
    fail(key, fmt::format("expected a list of {} numbers{}{}, got {}", out.size(), limits.empty() ? "" : " ", limits,
                          v.IsSequence() ? fmt::format("a list of {}", v.size()) : describe(v)));
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = number(v[i], fmt::format("{}[{}]", path_of(key), i), range, where(v[i]));
  return true;
}

bool Map::get(const char* key, std::array<double, 3>& out, const Range& range) { return get_numbers(key, out, range); }
bool Map::get(const char* key, std::array<double, 2>& out, const Range& range) { return get_numbers(key, out, range); }

bool Map::get(const char* key, std::vector<double>& out, const Range& range) {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return false;
  if (!v.IsSequence() || v.size() == 0)
    fail(key, fmt::format("expected a non-empty list of numbers{}{}, got {}", range.describe().empty() ? "" : " ",
                          range.describe(), describe(v)));
  out.assign(v.size(), 0.0);
  return get_numbers(key, out, range);
}

bool Map::get(const char* key, Vec3& out, const Range& range) {
  std::array<double, 3> a{};
  if (!get(key, a, range)) return false;
  out = {a[0], a[1], a[2]};
  return true;
}

bool Map::get(const char* key, std::string& out, std::initializer_list<std::string_view> choices) {
  return get(key, out, std::span<const std::string_view>(choices.begin(), choices.size()));
}

bool Map::get(const char* key, std::string& out, std::span<const std::string_view> choices) {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return false;
  out = word(v, path_of(key), choices, where(key));
  return true;
}

bool Map::get(const char* key, std::vector<std::string>& out, std::initializer_list<std::string_view> choices) {
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return false;
  if (present(v) && v.IsScalar()) {
    out = {word(v, path_of(key), {choices.begin(), choices.size()}, where(key))};
    return true;
  }
  if (!v.IsSequence() || v.size() == 0)
    fail(key, fmt::format("expected one of {} or a non-empty list of them, got {}",
                          join({choices.begin(), choices.size()}, "|"), describe(v)));
  std::vector<std::string> words;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string path = fmt::format("{}[{}]", path_of(key), i);
    std::string w = word(v[i], path, {choices.begin(), choices.size()}, where(v[i]));
    if (std::find(words.begin(), words.end(), w) != words.end())
      doc_->fail(where(v[i]), path, fmt::format("'{}' is listed twice", w));
    words.push_back(std::move(w));
  }
  out = std::move(words);
  return true;
}

}  // namespace cdem::yaml
