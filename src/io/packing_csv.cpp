#include "io/packing_csv.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace cdem {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto b = field.find_first_not_of(" \t\r");
    const auto e = field.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : field.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace

SpherePacking read_packing_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("cannot open packing file '{}': {}", path, std::strerror(errno)));
  std::string line;
  if (!std::getline(in, line) || split_fields(line) != std::vector<std::string>{"x", "y", "z", "r"})
    throw InputError(fmt::format("{}:1: the header must be 'x,y,z,r' (metres), got '{}'", path, line));
  SpherePacking p;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto f = split_fields(line);
    double v[4];
    bool ok = f.size() == 4;
    for (int k = 0; ok && k < 4; ++k) {
      const auto [ptr, ec] = std::from_chars(f[k].data(), f[k].data() + f[k].size(), v[k]);
      ok = ec == std::errc() && ptr == f[k].data() + f[k].size() && std::isfinite(v[k]);
    }
    if (!ok) throw InputError(fmt::format("{}:{}: expected four numbers x,y,z,r, got '{}'", path, line_no, line));
    if (!(v[3] > 0)) throw InputError(fmt::format("{}:{}: the radius must be positive, got {}", path, line_no, v[3]));
    p.centre.push_back({v[0], v[1], v[2]});
    p.radius.push_back(v[3]);
  }
  if (p.size() == 0) throw InputError(fmt::format("{}: no sphere in the packing file", path));
  return p;
}

std::string packing_csv(const SpherePacking& p) {
  std::string out = "x,y,z,r\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}\n", p.centre[i].x, p.centre[i].y, p.centre[i].z, p.radius[i]);
  return out;
}

}  // namespace cdem
