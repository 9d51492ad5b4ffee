#include "io/sweep_table.hpp"

#include <fmt/format.h>

namespace cdem {

namespace {

// A CSV field: quoted when it holds a comma, a quote or a newline (RFC 4180).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out.push_back('"');
    out.push_back(ch);
  }
  out.push_back('"');
  return out;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|') out.push_back('\\');
    out.push_back(ch);
  }
  return out;
}

}  // namespace

std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepRecord>& records) {
  std::string out = "run";
  for (const SweepAxis& a : axes) out.append(",").append(csv_field(a.key));
  out += ",test,young_modulus,poisson_ratio,peak_stress,peak_strain,ductility_D05,steps,wall_seconds,quasi_static,error\n";
  for (const SweepRecord& r : records) {
    out += csv_field(r.run);
    for (const std::string& v : r.values) out.append(",").append(csv_field(v));
    if (r.error.empty())
      out += fmt::format(",{},{:.9g},{:.9g},{:.9g},{:.9g},{},{},{:.3f},{},", r.test, r.young_modulus, r.poisson_ratio,
                         r.peak_stress, r.peak_strain, r.ductility_D05 ? fmt::format("{:.9g}", *r.ductility_D05) : "",
                         r.steps, r.wall_seconds, r.quasi_static ? "true" : "false");
    else
      out.append(",,,,,,,,,,").append(csv_field(r.error));
    out += "\n";
  }
  return out;
}

std::string sweep_markdown(const std::vector<SweepAxis>& axes, const std::vector<SweepRecord>& records) {
  std::string out = "| run |";
  std::string rule = "| --- |";
  for (const SweepAxis& a : axes) {
    out += fmt::format(" {} |", md_cell(a.key));
    rule += " --- |";
  }
  out += " test | E (GPa) | ν | peak (MPa) | peak strain (1e-3) | D0.5 (1e-3) | steps | wall (s) | quasi-static |\n";
  rule += " --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
  out += rule;
  for (const SweepRecord& r : records) {
    out += fmt::format("| {} |", md_cell(r.run));
    for (const std::string& v : r.values) out += fmt::format(" {} |", md_cell(v));
    if (r.error.empty())
      out += fmt::format(" {} | {:.4g} | {:.4g} | {:.4g} | {:.4g} | {} | {} | {:.1f} | {} |\n", r.test,
                         r.young_modulus * 1e-9, r.poisson_ratio, r.peak_stress * 1e-6, r.peak_strain * 1e3,
                         r.ductility_D05 ? fmt::format("{:.4g}", *r.ductility_D05 * 1e3) : "–", r.steps,
                         r.wall_seconds, r.quasi_static ? "yes" : "**no**");
    else
      out += fmt::format(" failed: {} | | | | | | | | |\n", md_cell(r.error));
  }
  return out;
}

}  // namespace cdem
