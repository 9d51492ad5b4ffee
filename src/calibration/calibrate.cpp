#include "calibration/calibrate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "calibration/monotone_root.hpp"
#include "core/error.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {

CalibrationTargets calibration_targets(const Case& c) {
  std::vector<std::string> missing;
  const TargetsConfig& t = c.targets;
  for (const auto& [name, value] : {std::pair{"young_modulus", t.young_modulus}, std::pair{"poisson_ratio", t.poisson_ratio},
                                    std::pair{"compressive_strength", t.compressive_strength},
                                    std::pair{"tensile_strength", t.tensile_strength}})
    if (!value) missing.push_back(std::string("targets.") + name);
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw InputError(fmt::format("{}: calibrate needs {} (Pa, -, Pa, Pa: the measured E, nu, fc, ft); add them to the "
                                 "targets section", c.file, list));
  }
  CalibrationTargets out;
  out.young_modulus = *t.young_modulus;
  out.poisson_ratio = *t.poisson_ratio;
  out.compressive_strength = *t.compressive_strength;
  out.tensile_strength = *t.tensile_strength;
  if (t.fracture_energy) {
    out.fracture_energy = *t.fracture_energy;
  } else {
    // fib Model Code 2010, Eq. 5.1-9: G_F = 73 fcm^0.18 (N/m, fcm in MPa).
    out.fracture_energy = 73 * std::pow(out.compressive_strength * 1e-6, 0.18);
    out.fracture_energy_estimated = true;
  }
  out.ductility_D05 = t.ductility_D05;
  out.peak_strain = t.peak_strain;
  return out;
}

namespace {

bool within(double value, double target, double tolerance) { return std::abs(value - target) <= tolerance * std::abs(target); }

}  // namespace

std::vector<std::string> targets_missed(const std::vector<std::string>& stages, const CalibrationTargets& t,
                                        const CalibrationConfig& tol, const std::optional<Measured>& elastic,
                                        const std::optional<Measured>& compression,
                                        const std::optional<Measured>& tension) {
  const auto has = [&](const char* s) { return std::find(stages.begin(), stages.end(), s) != stages.end(); };
  std::vector<std::string> missed;
  const auto check = [&](const char* name, std::optional<double> value, double target, double tolerance) {
    if (!value || target == 0 || within(*value, target, tolerance)) return;
    missed.push_back(fmt::format("{} {:.4g} ({:+.2f} %, tolerance {:g} %)", name, *value, 100 * (*value - target) / target,
                                 100 * tolerance));
  };
  if (has("elastic") && elastic) {
    check("E", elastic->young_modulus, t.young_modulus, tol.tolerance_young_modulus);
    check("nu", elastic->poisson_ratio, t.poisson_ratio, tol.tolerance_poisson_ratio);
  }
  if (has("strength") || has("ductility")) {
    if (tension) {
      check("ft", tension->peak_stress, t.tensile_strength, tol.tolerance_tensile_strength);
      check("G_F", tension->fracture_energy, t.fracture_energy, tol.tolerance_fracture_energy);
    }
    if (compression) check("fc", compression->peak_stress, t.compressive_strength, tol.tolerance_compressive_strength);
  }
  if (has("ductility") && compression && t.ductility_D05)
    check("D0.5", compression->ductility_D05, *t.ductility_D05, tol.tolerance_ductility_D05);
  return missed;
}

namespace {

std::string signed_error(double value, double target) { return fmt::format("{:+.2f} %", 100 * (value - target) / target); }

class Calibration {
 public:
  // warm_start: a point found on fewer packings; the stages start from it and the elastic stage
  // keeps its alpha, beta, gamma (no Fig. 8 sweep).
  Calibration(Evaluator& ev, const CalibrationTargets& t, const CalibrationLog& log,
              std::optional<Material> warm_start = std::nullopt)
      : ev_(ev), t_(t), cfg_(ev.base().calibration), log_(log), m_(warm_start.value_or(ev.base().material)),
        warm_(warm_start.has_value()) {}

  CalibrationOutcome run() {
    const auto has = [&](const char* s) { return std::find(cfg_.stages.begin(), cfg_.stages.end(), s) != cfg_.stages.end(); };
    try {
      if (has("elastic")) elastic_stage();
      if (has("strength")) strength_stage();
      if (has("ductility")) {
        if (!t_.ductility_D05)
          throw InputError(fmt::format("{}: calibration.stages has ductility but targets.ductility_D05 is missing",
                                       ev_.base().file));
        ductility_stage();
      }
      // The tests at the final parameters (read back when a stage ended on them); the strength tests
      // only when a stage calibrated strengths.
      test("final", TestKind::elastic, strength_parameters());
      if (has("strength") || has("ductility")) {
        test("final", TestKind::compression, strength_parameters());
        test("final", TestKind::tension, strength_parameters());
      }
      out_.finished = true;
    } catch (const RunCapReached& e) {
      out_.stopped = e.what();
      // m_ may hold a value the cap stopped before testing: end on the last tested point.
      if (!ev_.evaluations().empty()) m_ = ev_.evaluations().back().material;
    }
    out_.material = m_;
    // What was achieved: the tests of exactly that material (a kind not tested there stays empty).
    out_.elastic.reset(), out_.compression.reset(), out_.tension.reset();
    const auto final_material = material_json(m_);
    for (const Evaluation& e : ev_.evaluations()) {
      if (material_json(e.material) != final_material || e.stop_after_peak || e.measured.members != ev_.members()) continue;
      (e.kind == TestKind::elastic ? out_.elastic : e.kind == TestKind::compression ? out_.compression : out_.tension) =
          e.measured;
    }
    if (out_.finished) {
      // A later stage may move what an earlier one met (the ductility stage's eta and C0 move G_F).
      const std::vector<std::string> missed =
          targets_missed(cfg_.stages, t_, cfg_, out_.elastic, out_.compression, out_.tension);
      out_.converged = missed.empty();
      if (!missed.empty())
        out_.stopped = fmt::format("the final tests miss {}: a later stage moved what an earlier one had met",
                                   fmt::join(missed, ", "));
    }
    return out_;
  }

 private:
  Measured test(const std::string& stage, TestKind kind, const std::string& parameters,
               std::optional<double> stop_after_peak = std::nullopt) {
    const Evaluation e = ev_.run(stage, m_, kind, stop_after_peak);
    const Measured& r = e.measured;
    std::string result;
    switch (kind) {
      case TestKind::elastic:
        result = fmt::format("E {:.4g} GPa ({}), nu {:.4f} ({})", r.young_modulus * 1e-9,
                             signed_error(r.young_modulus, t_.young_modulus), r.poisson_ratio,
                             signed_error(r.poisson_ratio, t_.poisson_ratio));
        break;
      case TestKind::tension:
        result = fmt::format("ft {:.4g} MPa ({}), G_F {:.4g} J/m2 ({})", r.peak_stress * 1e-6,
                             signed_error(r.peak_stress, t_.tensile_strength), r.fracture_energy.value_or(0),
                             signed_error(r.fracture_energy.value_or(0), t_.fracture_energy));
        break;
      case TestKind::compression:
        result = fmt::format("fc {:.4g} MPa ({})", r.peak_stress * 1e-6, signed_error(r.peak_stress, t_.compressive_strength));
        if (r.ductility_D05)
          result += fmt::format(", D0.5 {:.3g}e-3{}", *r.ductility_D05 * 1e3,
                                t_.ductility_D05 ? fmt::format(" ({})", signed_error(*r.ductility_D05, *t_.ductility_D05)) : "");
        break;
    }
    if (r.members > 1) result += fmt::format(" [mean of {} seeds]", r.members);
    if (!e.repeated)
      log_(fmt::format("calibrate: run {:>2} {:<9} {:<11} {}: {} ({:.1f} s{}{})", ev_.evaluations().size(), stage,
                       to_string(kind), parameters, result, e.wall_seconds, e.reused ? ", kept from an earlier run" : "",
                       r.quasi_static ? "" : "; NOT quasi-static: lower its strain rate"));
    return r;
  }

  // Root finding on one parameter of m_, the unreachable ones reported as bad input (the targets).
  // A reversal smaller than the tolerance is scatter of the virtual tests, not a non-monotone response.
  double solve(RootProblem p, const std::function<double(double)>& f) {
    p.noise = std::max(p.noise, p.tolerance * std::abs(p.target));
    try {
      return find_monotone_root(p, f).best.x;
    } catch (const RootError& e) {
      if (e.unreachable()) throw InputError(fmt::format("{}: {}", ev_.base().file, e.what()));
      throw RunError(e.what());
    }
  }

  void elastic_stage() {
    if (warm_) return elastic_constants(m_.young_modulus, m_.poisson_ratio);
    // Fig. 8: Kn = E Sint / D, Ks = kappa Kn, at the target modulus, with the case's MTL.
    Material base = m_;
    base.young_modulus = t_.young_modulus;
    base.poisson_ratio = t_.poisson_ratio;
    out_.identification.clear();
    for (double kappa : cfg_.stiffness_ratios) {
      m_ = base;
      m_.stiffness_ratio = kappa;
      const Measured r = test("identify", TestKind::elastic, fmt::format("Ks/Kn = {:g}", kappa));
      out_.identification.push_back({kappa, r.young_modulus, r.poisson_ratio});
    }
    out_.elastic_fit = fit_micro_macro(out_.identification, t_.young_modulus);
    double nu_low = INFINITY, nu_high = -INFINITY;
    for (const auto& p : out_.identification) nu_low = std::min(nu_low, p.poisson_ratio), nu_high = std::max(nu_high, p.poisson_ratio);
    if (!(t_.poisson_ratio >= nu_low && t_.poisson_ratio <= nu_high))
      throw InputError(fmt::format("{}: targets.poisson_ratio = {:g} is out of reach: elastic tests at Ks/Kn from {:g} to "
                                   "{:g} gave nu from {:.4f} to {:.4f} on this packing",
                                   ev_.base().file, t_.poisson_ratio,
                                   *std::min_element(cfg_.stiffness_ratios.begin(), cfg_.stiffness_ratios.end()),
                                   *std::max_element(cfg_.stiffness_ratios.begin(), cfg_.stiffness_ratios.end()), nu_low,
                                   nu_high));
    m_ = base;
    m_.micro_macro = out_.elastic_fit.coefficients;
    m_.stiffness_ratio.reset();
    elastic_constants(t_.young_modulus, t_.poisson_ratio);
  }

  // The input modulus and Poisson's ratio of Eq. 2 at m_'s alpha, beta, gamma, from a first guess.
  void elastic_constants(double modulus, double first_poisson_ratio) {
    // nu depends on Ks/Kn only, so on the input nu of Eq. 2; E is proportional to the input modulus at a
    // given Ks/Kn: nu is found first, each test also rescaling the modulus for the next.
    const auto describe = [&] {
      return fmt::format("E_in {:.5g} GPa, nu_in {:.5f}, alpha {:.4f}, beta {:.4f}, gamma {:.4f}", m_.young_modulus * 1e-9,
                         m_.poisson_ratio, m_.micro_macro.alpha, m_.micro_macro.beta, m_.micro_macro.gamma);
    };
    RootProblem p{"material.poisson_ratio", "nu", t_.poisson_ratio, 0.0, 0.999 * max_poisson_ratio(m_.micro_macro), first_poisson_ratio,
                  cfg_.tolerance_poisson_ratio, 8, true};
    m_.poisson_ratio = solve(p, [&](double nu) {
      m_.poisson_ratio = nu;
      m_.young_modulus = modulus;
      const Measured r = test("elastic", TestKind::elastic, describe());
      modulus *= t_.young_modulus / r.young_modulus;
      return r.poisson_ratio;
    });
    for (int k = 0; k < 4; ++k) {
      m_.young_modulus = modulus;
      const Measured r = test("elastic", TestKind::elastic, describe());
      if (within(r.young_modulus, t_.young_modulus, cfg_.tolerance_young_modulus) &&
          within(r.poisson_ratio, t_.poisson_ratio, cfg_.tolerance_poisson_ratio))
        return;
      modulus *= t_.young_modulus / r.young_modulus;
    }
    throw RunError(fmt::format("the elastic stage did not meet E and nu within {:g} % and {:g} % in 4 corrections of the "
                               "input modulus: the response is too noisy for the tolerances; loosen them",
                               100 * cfg_.tolerance_young_modulus, 100 * cfg_.tolerance_poisson_ratio));
  }

  std::string strength_parameters() const {
    return fmt::format("T {:.4g} MPa, zeta {:.4g}, C0 {:.4g} MPa, eta {:.4g}", m_.tension_cutoff * 1e-6, m_.softening,
                       m_.cohesion * 1e-6, m_.mtl.eta);
  }

  // ft and G_F from T and zeta at the current C0 and eta. ft is nearly proportional to T and the
  // fracture energy nearly to T^2 (a link dissipates T^2 (1 + zeta) D_init / (2 E_n) per area,
  // docs/model.md 1.4), but ft also moves with zeta (by 25 % from zeta 13 to 6 with the linked skin),
  // so solving one after the other converges slowly. Each tension test therefore also rescales T by
  // target/ft, and zeta is solved on the fracture energy the test predicts at that rescaled T,
  // G_F (ft_target / ft)^2: one root in zeta, T following it; then T alone while G_F holds.
  void tension_parameters() {
    const auto tension = [&] {
      const Measured r = test("strength", TestKind::tension, strength_parameters());
      if (r.stop_reason != StopReason::post_peak || !r.fracture_energy)
        throw RunError("a tension test reached test.stop.max_strain before softening past its peak: "
                       "its fracture energy is incomplete (raise test.stop.max_strain)");
      return r;
    };
    const auto rescaled = [&](const Measured& r) {
      return std::clamp(m_.tension_cutoff * t_.tensile_strength / r.peak_stress, cfg_.bounds_tension_cutoff[0],
                        cfg_.bounds_tension_cutoff[1]);
    };
    for (int round = 0; round < 4; ++round) {
      std::vector<std::pair<double, double>> cutoff_of;  // zeta tried -> T rescaled after its test
      double cutoff = m_.tension_cutoff;
      m_.softening = solve({"material.softening", "G_F at ft", t_.fracture_energy, cfg_.bounds_softening[0],
                            cfg_.bounds_softening[1], m_.softening, cfg_.tolerance_fracture_energy, 8, true},
                           [&](double x) {
                             m_.softening = x;
                             m_.tension_cutoff = cutoff;
                             const Measured r = tension();
                             const double ratio = t_.tensile_strength / r.peak_stress;
                             cutoff = rescaled(r);
                             cutoff_of.emplace_back(x, cutoff);
                             return *r.fracture_energy * ratio * ratio;
                           });
      for (const auto& [zeta, t] : cutoff_of)
        if (zeta == m_.softening) m_.tension_cutoff = t;
      for (int k = 0; k < 4; ++k) {
        const Measured r = tension();
        if (!within(*r.fracture_energy, t_.fracture_energy, cfg_.tolerance_fracture_energy)) break;  // zeta again
        if (within(r.peak_stress, t_.tensile_strength, cfg_.tolerance_tensile_strength)) return;
        m_.tension_cutoff = rescaled(r);
      }
    }
    throw RunError("T and zeta did not meet ft and G_F together in 4 rounds: loosen calibration.tolerance");
  }

  // C0 for fc. The strength stage needs the peak only: its tests stop at 0.9 of it, past the peak
  // (about 40 % fewer steps); the ductility stage's run on to D0.5. Sets m_.cohesion.
  // Past some C0 no link fails in shear before the peak, and fc stops growing (the same fc, bit for
  // bit, at every larger C0; 65.1 MPa for C50 at eta = 5 on the jittered prism): a target above that
  // plateau is out of reach of C0, and eta, which raises it (the paper's Fig. 15), is solved for fc
  // at the plateau's C0 instead.
  // eta_for_plateau: false in the ductility stage, whose eta is D0.5's: a plateau is then refused.
  void compressive_strength(const std::string& stage, std::optional<double> stop_after_peak, bool eta_for_plateau) {
    struct Plateau {
      double cohesion;
    };
    const auto fc = [&] { return test(stage, TestKind::compression, strength_parameters(), stop_after_peak).peak_stress; };
    std::vector<RootSample> seen;
    try {
      m_.cohesion = solve({"material.cohesion", "fc", t_.compressive_strength, cfg_.bounds_cohesion[0], cfg_.bounds_cohesion[1],
                           m_.cohesion, cfg_.tolerance_compressive_strength, 8, true},
                          [&](double x) {
                            m_.cohesion = x;
                            const double y = fc();
                            for (const RootSample& s : seen)  // a larger C0 that changed nothing, below the target
                              if (x != s.x && y == s.y && y < t_.compressive_strength) throw Plateau{std::min(x, s.x)};
                            seen.push_back({x, y});
                            return y;
                          });
      return;
    } catch (const Plateau& p) {
      m_.cohesion = p.cohesion;
    }
    if (!eta_for_plateau)
      throw InputError(fmt::format("{}: targets.compressive_strength = {:g} MPa is out of reach at the eta that meets "
                                   "targets.ductility_D05 (eta = {:.4g}): fc no longer grows with C0 beyond {:.4g} MPa (no "
                                   "shear failure before the peak); lower one of the two targets, or leave ductility out "
                                   "of calibration.stages",
                                   ev_.base().file, t_.compressive_strength * 1e-6, m_.mtl.eta, m_.cohesion * 1e-6));
    log_(fmt::format("calibrate: fc no longer grows with C0 beyond {:.4g} MPa (no shear failure before the peak): eta "
                     "is solved for fc", m_.cohesion * 1e-6));
    m_.mtl.eta = solve({"material.mtl.eta", "fc", t_.compressive_strength, cfg_.bounds_eta[0], cfg_.bounds_eta[1], m_.mtl.eta,
                        cfg_.tolerance_compressive_strength, 8, false},
                       [&](double x) {
                         m_.mtl.eta = x;
                         return fc();
                       });
  }

  // Tension, then C0 from compression, until ft still holds with the new C0.
  void strength_stage() {
    for (int round = 0; round < 3; ++round) {
      tension_parameters();
      compressive_strength("strength", 0.9, true);
      const Measured r = test("strength", TestKind::tension, strength_parameters());
      if (within(r.peak_stress, t_.tensile_strength, cfg_.tolerance_tensile_strength)) return;
    }
    throw RunError("C0 and T did not meet fc and ft together in 3 rounds: loosen calibration.tolerance");
  }

  // eta for D0.5, C0 again for fc; then T and zeta again if ft moved.
  void ductility_stage() {
    for (int round = 0; round < 3; ++round) {
      // D0.5, a post-peak measure, scatters by about a tenth from one eta to the next (1.89, 1.73, 1.95e-3
      // at eta 8.7, 10.5, 12.7 for R30A7 dry): reversals within twice the tolerance are scatter.
      m_.mtl.eta = solve({"material.mtl.eta", "D0.5", *t_.ductility_D05, cfg_.bounds_eta[0], cfg_.bounds_eta[1], m_.mtl.eta,
                          cfg_.tolerance_ductility_D05, 8, true, 2 * cfg_.tolerance_ductility_D05 * *t_.ductility_D05},
                         [&](double x) {
                           m_.mtl.eta = x;
                           const Measured r = test("ductility", TestKind::compression, strength_parameters());
                           if (!r.ductility_D05)
                             throw RunError("a compression test stopped before its stress fell to half the peak: no D0.5 "
                                            "(raise test.stop.max_strain)");
                           return *r.ductility_D05;
                         });
      compressive_strength("ductility", std::nullopt, false);
      const Measured c = test("ductility", TestKind::compression, strength_parameters());
      const Measured t = test("ductility", TestKind::tension, strength_parameters());
      const bool ft_ok = within(t.peak_stress, t_.tensile_strength, cfg_.tolerance_tensile_strength);
      if (!ft_ok) tension_parameters();
      if (ft_ok && c.ductility_D05 && within(*c.ductility_D05, *t_.ductility_D05, cfg_.tolerance_ductility_D05) &&
          within(c.peak_stress, t_.compressive_strength, cfg_.tolerance_compressive_strength))
        return;
    }
    throw RunError("eta, C0 and T did not meet D0.5, fc and ft together in 3 rounds: loosen calibration.tolerance");
  }

  Evaluator& ev_;
  const CalibrationTargets& t_;
  const CalibrationConfig& cfg_;
  const CalibrationLog& log_;
  Material m_;
  bool warm_ = false;
  CalibrationOutcome out_;
};

}  // namespace

CalibrationOutcome calibrate(Evaluator& evaluator, const CalibrationTargets& targets, const CalibrationLog& log) {
  const int packings = evaluator.packing_count();
  if (packings == 1) return Calibration(evaluator, targets, log).run();
  // Two phases, for the cost: the whole search on the first seed alone, then the same stages on the
  // ensemble from that point, where each unknown needs a correction of the order of the seed
  // scatter (one or two evaluations) rather than a search.
  // An exception leaves the evaluator on the phase it stopped in: evaluator.members() says which.
  evaluator.use_members(1);
  log(fmt::format("calibrate: phase 1 of 2: the first seed ({}) alone", evaluator.seeds().front()));
  CalibrationOutcome first = Calibration(evaluator, targets, log).run();
  if (!first.finished) return first;  // the cap stopped it; a point that only misses a tolerance goes on
  evaluator.use_members(packings);
  log(fmt::format("calibrate: phase 2 of 2: the mean over the seeds {} from phase 1's point",
                  fmt::join(evaluator.seeds(), ", ")));
  CalibrationOutcome out = Calibration(evaluator, targets, log, first.material).run();
  out.members = packings;
  out.identification = first.identification;
  out.elastic_fit = first.elastic_fit;
  if (!out.converged && !out.elastic && !out.compression && !out.tension) {
    // The cap stopped phase 2 before it tested a point on every seed: phase 1's results stand.
    first.converged = false;
    first.stopped = out.stopped;
    return first;
  }
  return out;
}

}  // namespace cdem
