#include "calibration/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "lab/uniaxial_test.hpp"

namespace cdem {

namespace {

struct Row {
  const char* key;    // of targets / achieved
  const char* label;  // for the tables
  double scale;       // to the unit of the label
  std::optional<double> target, achieved;
  double tolerance;
  std::optional<double> sd;  // over the seeds of an ensemble calibration
};

std::vector<Row> rows(const CalibrationRecord& r) {
  const CalibrationOutcome& o = r.outcome;
  const CalibrationConfig& cfg = r.c.calibration;
  // A quantity of a test and its sd over the seeds: Measured and MeasuredSpread name their fields alike.
  struct Value {
    std::optional<double> achieved, sd;
  };
  const auto pick = [](const std::optional<Measured>& m, auto field) -> Value {
    if (!m) return {};
    return {field(*m), m->spread ? field(*m->spread) : std::nullopt};
  };
  const auto E = pick(o.elastic, [](const auto& m) -> std::optional<double> { return m.young_modulus; });
  const auto nu = pick(o.elastic, [](const auto& m) -> std::optional<double> { return m.poisson_ratio; });
  const auto fc = pick(o.compression, [](const auto& m) -> std::optional<double> { return m.peak_stress; });
  const auto ft = pick(o.tension, [](const auto& m) -> std::optional<double> { return m.peak_stress; });
  const auto gf = pick(o.tension, [](const auto& m) { return m.fracture_energy; });
  const auto d05 = pick(o.compression, [](const auto& m) { return m.ductility_D05; });
  const auto eps = pick(o.compression, [](const auto& m) -> std::optional<double> { return m.peak_strain; });
  const CalibrationTargets& t = r.targets;
  return {{"young_modulus", "E (GPa)", 1e-9, t.young_modulus, E.achieved, cfg.tolerance_young_modulus, E.sd},
          {"poisson_ratio", "ν", 1, t.poisson_ratio, nu.achieved, cfg.tolerance_poisson_ratio, nu.sd},
          {"compressive_strength", "fc (MPa)", 1e-6, t.compressive_strength, fc.achieved, cfg.tolerance_compressive_strength,
           fc.sd},
          {"tensile_strength", "ft (MPa)", 1e-6, t.tensile_strength, ft.achieved, cfg.tolerance_tensile_strength, ft.sd},
          {"fracture_energy", "G_F (J/m²)", 1, t.fracture_energy, gf.achieved, cfg.tolerance_fracture_energy, gf.sd},
          {"ductility_D05", "D0.5 (1e-3)", 1e3, t.ductility_D05, d05.achieved, cfg.tolerance_ductility_D05, d05.sd},
          {"peak_strain", "compression peak strain (1e-3)", 1e3, t.peak_strain, eps.achieved, 0, eps.sd}};
}

// "0.203 (0.7 %)": the sd in the row's unit and relative to the achieved value.
std::string sd_text(const Row& row) {
  if (!row.sd) return "-";
  return fmt::format("{:.3g} ({:.1f} %)", *row.sd * row.scale,
                     row.achieved && *row.achieved != 0 ? 100 * *row.sd / std::abs(*row.achieved) : 0.0);
}

nlohmann::ordered_json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

}  // namespace

nlohmann::ordered_json calibration_json(const CalibrationRecord& r) {
  nlohmann::ordered_json j;
  j["case"] = r.c.file;
  j["converged"] = r.outcome.converged;
  if (!r.outcome.stopped.empty()) j["stopped"] = r.outcome.stopped;
  j["stages"] = r.c.calibration.stages;
  j["parameters"] = material_json(r.outcome.material);
  nlohmann::ordered_json achieved, targets, errors, sd;
  for (const Row& row : rows(r)) {
    achieved[row.key] = optional_json(row.achieved);
    sd[row.key] = optional_json(row.sd);
    targets[row.key] = optional_json(row.target);
    errors[row.key] = row.achieved && row.target ? nlohmann::ordered_json((*row.achieved - *row.target) / *row.target)
                                                 : nlohmann::ordered_json();
  }
  j["seeds"] = r.seeds;
  j["achieved"] = achieved;  // the mean over the seeds
  j["sd"] = sd;              // over the seeds (null with one)
  j["targets"] = targets;
  j["fracture_energy_estimated"] = r.targets.fracture_energy_estimated;
  j["errors"] = errors;
  j["peak_strains"] = {{"compression", r.outcome.compression ? nlohmann::ordered_json(r.outcome.compression->peak_strain)
                                                             : nlohmann::ordered_json()},
                       {"tension", r.outcome.tension ? nlohmann::ordered_json(r.outcome.tension->peak_strain)
                                                     : nlohmann::ordered_json()}};
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& p : r.outcome.identification)
    points.push_back({{"stiffness_ratio", p.stiffness_ratio},
                      {"young_modulus", p.young_modulus},
                      {"modulus_ratio", p.young_modulus / r.targets.young_modulus},
                      {"poisson_ratio", p.poisson_ratio}});
  const MicroMacro& mm = r.outcome.elastic_fit.coefficients;
  j["elastic_fit"] = {{"alpha", mm.alpha}, {"beta", mm.beta}, {"gamma", mm.gamma},
                      {"rms_poisson", r.outcome.elastic_fit.rms_poisson}, {"rms_modulus", r.outcome.elastic_fit.rms_modulus},
                      {"points", points}};
  nlohmann::ordered_json evals = nlohmann::ordered_json::array();
  for (const Evaluation& e : r.evaluations)
    evals.push_back({{"key", e.key}, {"stage", e.stage}, {"test", to_string(e.kind)}, {"material", material_json(e.material)},
                     {"measured", measured_json(e.measured)}, {"member_keys", e.member_keys},
                     {"wall_seconds", e.wall_seconds}, {"reused", e.reused}});
  j["evaluations"] = evals;
  double test_seconds = 0;
  for (const Evaluation& e : r.evaluations) test_seconds += e.wall_seconds;
  j["test_seconds"] = test_seconds;
  j["wall_seconds"] = r.wall_seconds;
  return j;
}

std::string calibration_table(const CalibrationRecord& r) {
  const bool ensemble = r.seeds.size() > 1;
  std::string out = fmt::format("{:<32} {:>10} {:>10} {:>9} {:>9}{}\n", "quantity", ensemble ? "mean" : "achieved", "target",
                                "error", "tolerance", ensemble ? fmt::format(" {:>16}", "sd over seeds") : "");
  for (const Row& row : rows(r)) {
    if (!row.achieved && !row.target) continue;
    const std::string a = row.achieved ? fmt::format("{:.4g}", *row.achieved * row.scale) : "-";
    const std::string t = row.target ? fmt::format("{:.4g}", *row.target * row.scale) : "-";
    const std::string e = row.achieved && row.target ? fmt::format("{:+.2f}%", 100 * (*row.achieved - *row.target) / *row.target) : "-";
    const std::string tol = row.tolerance > 0 && row.target ? fmt::format("{:g}%", 100 * row.tolerance) : "-";
    out += fmt::format("{:<32} {:>10} {:>10} {:>9} {:>9}{}\n", row.label, a, t, e, tol,
                       ensemble ? fmt::format(" {:>16}", sd_text(row)) : "");
  }
  return out;
}

std::string calibration_markdown(const CalibrationRecord& r) {
  const Material& m = r.outcome.material;
  const CalibrationOutcome& o = r.outcome;
  std::string md = fmt::format("# Calibration of `{}`\n\n", r.c.file);
  md += o.converged ? "Every target is met within its tolerance.\n\n"
                    : fmt::format("**Not converged**: {}. The parameters below are the last point reached.\n\n", o.stopped);
  md += "## Elastic identification (the paper's Fig. 8 and Table 4)\n\n";
  if (!o.identification.empty()) {
    md += "Elastic tests with Kn = E Sint / D_init and Ks = κ Kn ([elastic_fit.png](elastic_fit.png)):\n\n";
    md += "| κ = Ks/Kn | E (GPa) | E / E_input | ν |\n| ---: | ---: | ---: | ---: |\n";
    for (const auto& p : o.identification)
      md += fmt::format("| {:g} | {:.3f} | {:.4f} | {:.4f} |\n", p.stiffness_ratio, p.young_modulus * 1e-9,
                        p.young_modulus / r.targets.young_modulus, p.poisson_ratio);
    md += fmt::format("\nFit: α = {:.4f}, β = {:.4f}, γ = {:.4f} (rms residuals: ν {:.2g}, E/E_input {:.2g}); the paper's "
                      "packing: 4.4, 3.34, 4.57 with the MTL, 4.24, 3.4524, 5.04 without.\n\n",
                      o.elastic_fit.coefficients.alpha, o.elastic_fit.coefficients.beta, o.elastic_fit.coefficients.gamma,
                      o.elastic_fit.rms_poisson, o.elastic_fit.rms_modulus);
  } else {
    md += "Not run (calibration.stages).\n\n";
  }
  md += "## Identified parameters (the paper's Table 5)\n\n";
  md += "| E_in (GPa) | ν_in | α | β | γ | T (MPa) | C0 (MPa) | ζ | βr | η | Φi (°) |\n";
  md += "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  md += fmt::format("| {:.4f} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {:g} | {:.4f} | {:g} |\n\n",
                    m.young_modulus * 1e-9, m.poisson_ratio, m.micro_macro.alpha, m.micro_macro.beta, m.micro_macro.gamma,
                    m.tension_cutoff * 1e-6, m.cohesion * 1e-6, m.softening, m.mtl.beta_r, m.mtl.eta,
                    m.friction_angle_cohesive);
  md += "## Achieved against the targets (the paper's Table 6)\n\n";
  if (r.seeds.size() > 1)
    md += fmt::format("Each value is the mean over the packings of the seeds {} (calibration.seeds), the standard deviation "
                      "beside it.\n\n", fmt::join(r.seeds, ", "));
  md += "| quantity | achieved | target | error | tolerance | sd over seeds |\n| --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const Row& row : rows(r)) {
    if (!row.achieved && !row.target) continue;
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", row.label,
                      row.achieved ? fmt::format("{:.4g}", *row.achieved * row.scale) : "–",
                      row.target ? fmt::format("{:.4g}", *row.target * row.scale) : "–",
                      row.achieved && row.target ? fmt::format("{:+.2f} %", 100 * (*row.achieved - *row.target) / *row.target) : "–",
                      row.tolerance > 0 && row.target ? fmt::format("{:g} %", 100 * row.tolerance) : "reported only",
                      sd_text(row));
  }
  if (r.targets.fracture_energy_estimated)
    md += "\nG_F target estimated with fib Model Code 2010, G_F = 73 fcm^0.18 N/m (no targets.fracture_energy given).\n";
  double seconds = 0;
  for (const Evaluation& e : r.evaluations) seconds += e.wall_seconds;
  md += fmt::format("\n{} virtual tests, {:.0f} s of tests, {:.0f} s in all; final curves in [curves.png](curves.png).\n",
                    r.evaluations.size(), seconds, r.wall_seconds);
  return md;
}

}  // namespace cdem
