#include "io/sweep_grid.hpp"

#include <fmt/format.h>

#include <cctype>

#include "core/error.hpp"

namespace cdem {

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

}  // namespace

SweepAxis parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError(fmt::format("--vary '{}': expected key.path=v1,v2,... (e.g. --vary material.softening=3,6,13)", text));
  SweepAxis axis;
  axis.key = trim(text.substr(0, eq));
  if (axis.key.empty()) throw InputError(fmt::format("--vary '{}': the key before '=' is empty", text));
  const std::string list = text.substr(eq + 1);
  if (trim(list).empty())
    throw InputError(fmt::format("--vary {}: no values after '=' (expected {}=v1,v2,...)", axis.key, axis.key));
  int depth = 0;
  char quote = 0;
  std::string current;
  auto close = [&] {
    const std::string v = trim(current);
    if (v.empty())
      throw InputError(fmt::format("--vary {}: value {} of '{}' is empty", axis.key, axis.values.size() + 1, list));
    axis.values.push_back(v);
    current.clear();
  };
  for (char ch : list) {
    if (quote) {
      if (ch == quote) quote = 0;
    } else if (ch == '\'' || ch == '"') {
      quote = ch;
    } else if (ch == '[' || ch == '{') {
      ++depth;
    } else if (ch == ']' || ch == '}') {
      --depth;
    } else if (ch == ',' && depth == 0) {
      close();
      continue;
    }
    current += ch;
  }
  if (depth != 0 || quote)
    throw InputError(fmt::format("--vary {}: unbalanced brackets or quotes in '{}'", axis.key, list));
  close();
  return axis;
}

std::vector<std::vector<std::string>> sweep_grid(const std::vector<SweepAxis>& axes) {
  for (std::size_t i = 0; i < axes.size(); ++i)
    for (std::size_t j = i + 1; j < axes.size(); ++j)
      if (axes[i].key == axes[j].key)
        throw InputError(fmt::format("--vary {}: given twice; put all its values in one --vary", axes[i].key));
  std::vector<std::vector<std::string>> grid{{}};
  for (const SweepAxis& axis : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& point : grid)
      for (const std::string& v : axis.values) {
        next.push_back(point);
        next.back().push_back(v);
      }
    grid = std::move(next);
  }
  return axes.empty() ? std::vector<std::vector<std::string>>{} : grid;
}

std::vector<std::string> sweep_overrides(const std::vector<SweepAxis>& axes, const std::vector<std::string>& point) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < axes.size(); ++k) out.push_back(fmt::format("{}={}", axes[k].key, point.at(k)));
  return out;
}

std::string sweep_run_name(std::size_t index, const std::vector<SweepAxis>& axes, const std::vector<std::string>& point) {
  std::string name = fmt::format("{:03d}", index);
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const std::string& key = axes[k].key;
    const auto dot = key.rfind('.');
    std::string part = fmt::format("_{}={}", dot == std::string::npos ? key : key.substr(dot + 1), point.at(k));
    for (char& ch : part)
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '+' && ch != '=' && ch != '_')
        ch = '-';
    name += part;
  }
  return name;
}

}  // namespace cdem
