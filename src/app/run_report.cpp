#include "app/run_report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/clock.hpp"
#include "lab/test_outputs.hpp"

namespace cdem {


ProgressReporter::ProgressReporter(std::string name, double every_seconds, bool quiet)
    : name_(std::move(name)), every_(every_seconds), quiet_(quiet), last_(Clock::now()) {}

void ProgressReporter::row(const UniaxialTest& test, const CurveRow& row) {
  if (quiet_ || every_ <= 0) return;
  const auto now = Clock::now();
  const double wall = std::chrono::duration<double>(now - last_).count();
  const double communication = test.simulation().phase_times().communication;
  if (first_) {
    first_ = false;
    last_ = now;
    last_steps_ = row.steps;
    last_communication_ = communication;
    return;
  }
  if (wall < every_) return;
  const double rate = static_cast<double>(row.steps - last_steps_) / wall;
  const double dt = test.simulation().time_step();
  const double steps_to_max = (test.max_strain() - row.strain_axial) / (test.strain_rate() * dt);
  const double mean = 0.5 * (row.reaction_low + row.reaction_high);
  const std::string mpi = test.simulation().domain().distributed()
                              ? fmt::format(" (MPI {:.3g} ms/step)", 1e3 * (communication - last_communication_) /
                                                                         static_cast<double>(row.steps - last_steps_))
                              : "";
  fmt::print(stderr,
             "{}: strain {:.4e} (stop at {:.3g} or after the peak), stress {:.4g} MPa (peak {:.4g}), Ek/Ee {:.2g}, "
             "platen reactions differ {:.2g} %, broken links {}, step {} at {:.0f} steps/s{}, at most {:.0f} s left\n",
             name_, row.strain_axial, test.max_strain(), row.stress_axial * 1e-6, test.peak_stress() * 1e-6,
             row.elastic_energy > 0 ? row.kinetic_energy / row.elastic_energy : 0.0,
             mean != 0 ? 100 * std::abs(row.reaction_low - row.reaction_high) / std::abs(mean) : 0.0,
             row.broken_links(), row.steps, rate, mpi, rate > 0 ? steps_to_max / rate : 0.0);
  last_ = now;
  last_steps_ = row.steps;
  last_communication_ = communication;
}

void print_test_end(const std::string& name, const TestResult& r, const PhaseTimes& t, const RunTimer& timer,
                    bool quiet) {
  if (!r.quasi_static) fmt::print(stderr, "{}: warning: {}\n", name, quasi_static_warning(r));
  if (quiet) return;
  const double total = timer.total();
  const double solver = t.detection + t.laws + t.zero_and_energy + t.integration;
  const double other = std::max(0.0, total - solver - timer.output - timer.checkpoint);
  fmt::print(stderr, "{}: {} steps, stop: {}, peak {:.4g} MPa at strain {:.4e}, {} links broken ({} tensile, {} shear)\n",
             name, r.steps, enum_name(r.stop_reason), r.peak_stress * 1e-6, r.peak_strain, r.broken_tensile + r.broken_shear,
             r.broken_tensile, r.broken_shear);
  fmt::print(stderr, "{}: phase            seconds   %  (this invocation)\n", name);
  auto line = [&](const char* phase, double s) {
    fmt::print(stderr, "{}:   {:<14} {:9.2f} {:5.1f}\n", name, phase, s, total > 0 ? 100 * s / total : 0.0);
  };
  line("detection", t.detection);
  line("laws+sums", t.laws);
  line("zero+energy", t.zero_and_energy);
  line("integration", t.integration);
  if (t.communication > 0) line("(of which MPI)", t.communication);
  line("output", timer.output);
  line("checkpoint", timer.checkpoint);
  line("measure+other", other);
  line("total", total);
}

namespace {

struct Quantity {
  const char* label;
  const char* test;
  const char* key;
  double scale;
  const std::optional<double>* target;
};

}  // namespace

void print_summary_table(const nlohmann::ordered_json& summary, const TargetsConfig& targets) {
  // E and nu from the elastic test when there is one: the compression window (0.1-0.4 fc) already
  // holds rolling plasticity, which raises nu (README "Virtual lab").
  const char* elastic_test = summary.contains("elastic")       ? "elastic"
                             : summary.contains("compression") ? "compression"
                                                               : "tension";
  const Quantity rows[] = {{"E (GPa)", elastic_test, "young_modulus", 1e-9, &targets.young_modulus},
                           {"nu", elastic_test, "poisson_ratio", 1, &targets.poisson_ratio},
                           {"fc (MPa)", "compression", "peak_stress", 1e-6, &targets.compressive_strength},
                           {"ft (MPa)", "tension", "peak_stress", 1e-6, &targets.tensile_strength},
                           {"D0.5 (1e-3)", "compression", "ductility_D05", 1e3, &targets.ductility_D05}};
  fmt::print("{:<12} {:>10} {:>10} {:>9}\n", "quantity", "cdem", "target", "error");
  for (const Quantity& q : rows) {
    if (!summary.contains(q.test) || !summary[q.test].contains(q.key) || summary[q.test][q.key].is_null()) continue;
    const double v = summary[q.test][q.key].get<double>() * q.scale;
    if (*q.target) {
      const double t = **q.target * q.scale;
      fmt::print("{:<12} {:>10.4g} {:>10.4g} {:>+8.1f}%\n", q.label, v, t, 100 * (v - t) / t);
    } else {
      fmt::print("{:<12} {:>10.4g} {:>10} {:>9}\n", q.label, v, "-", "-");
    }
  }
  if (summary.contains("compression") && summary.contains("tension")) {
    const double fc = summary["compression"]["peak_stress"], ft = summary["tension"]["peak_stress"];
    if (ft > 0) fmt::print("{:<12} {:>10.4g}\n", "fc/ft", fc / ft);
  }
}

}  // namespace cdem
