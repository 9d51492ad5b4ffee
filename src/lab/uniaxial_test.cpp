#include "lab/uniaxial_test.hpp"

#include "core/interrupt.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "lab/measurements.hpp"

namespace cdem {

TestKind test_kind(const std::string& name) {
  if (name == "compression") return TestKind::compression;
  if (name == "tension") return TestKind::tension;
  if (name == "elastic") return TestKind::elastic;
  throw InputError(fmt::format("test.type: unknown test '{}' (expected compression, tension or elastic)", name));
}

const char* to_string(TestKind kind) {
  switch (kind) {
    case TestKind::compression: return "compression";
    case TestKind::tension: return "tension";
    case TestKind::elastic: return "elastic";
  }
  return "?";
}

namespace {

double mean_radius(const Assembly& a) {
  const auto& r = a.spheres.radius;
  return std::accumulate(r.begin(), r.end(), 0.0) / static_cast<double>(r.size());
}

// The next strain at which something is due, past `strain`. Stepped by `every` (the marks then
// fall where they always have), unless that would take more than a million additions: after a jump
// of the strain (a resumed run, an extreme interval), it restarts from the strain itself.
void advance_mark(double& next, double strain, double every) {
  if (strain - next > 1e6 * every) next = strain;
  while (next <= strain) next += every;
}

}  // namespace

UniaxialTest::UniaxialTest(const Assembly& a, const LabCase& c, TestKind kind, std::shared_ptr<const Communicator> ranks)
    : sim_(make_uniaxial_simulation(a, c, direction_of(kind), cdem::strain_rate(c, a, kind), std::move(ranks))),
      kind_(kind),
      geometry_(uniaxial_geometry(a, c.specimen.platen_thickness)),
      rate_(cdem::strain_rate(c, a, kind)),
      ramp_time_(c.test.initial_velocity_field ? 0.0 : c.test.ramp_strain / rate_),
      max_strain_(kind == TestKind::elastic ? c.test.elastic_max_strain : c.test.max_strain),
      post_peak_ratio_(kind == TestKind::tension ? c.test.post_peak_stress_ratio_tension.value_or(c.test.post_peak_stress_ratio)
                                                 : c.test.post_peak_stress_ratio),
      row_every_(c.output.curve_every_strain),
      vtk_every_(c.output.vtk_every_strain),
      elastic_window_(kind == TestKind::elastic ? c.test.elastic_test_window : c.test.elastic_window),
      sense_(kind == TestKind::tension ? -1.0 : 1.0),
      initial_(a.spheres.centre) {
  const double low_face = a.box_min.x + c.specimen.platen_thickness;
  const double high_face = a.box_max.x - c.specimen.platen_thickness;
  // docs/model.md 2: the fit leaves out about 2 mean radii near the surfaces and the platens.
  interior_ = interior_particles(initial_, a.group, a.near_surface, low_face, high_face, 2 * mean_radius(a));
  for (std::uint32_t i = 0; i < a.group.size(); ++i) {
    if (a.group[i] == platen_low_x) low_platen_.push_back(i);
    if (a.group[i] == platen_high_x) high_platen_.push_back(i);
  }
  initial_gap_ = initial_[high_platen_.front()].x - initial_[low_platen_.front()].x;
  sim_.share_positions({low_platen_.front(), high_platen_.front()});  // platen_strain() at every step, on every rank

  Particles& p = sim_.particles();
  if (c.test.initial_velocity_field) {  // the platens start at full speed over a uniformly straining specimen
    const double v_low = sim_.groups()[0].velocity.x, v_high = sim_.groups()[1].velocity.x;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double s = std::clamp((p.position[i].x - low_face) / (high_face - low_face), 0.0, 1.0);
      p.velocity[i].x = p.group[i] == platen_low_x ? v_low : p.group[i] == platen_high_x ? v_high
                                                                                         : v_low + s * (v_high - v_low);
    }
  }
  sim_.set_velocity_ramp(ramp_at(0));
}

double UniaxialTest::ramp_at(double time) const {
  if (time >= ramp_time_) return 1.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * time / ramp_time_));  // smooth start: no jerk at t = 0
}

double UniaxialTest::platen_strain() const {
  // A prescribed x velocity moves every DE of a platen alike: one DE per platen gives the gap.
  const auto& x = sim_.particles().position;
  const double gap = x[high_platen_.front()].x - x[low_platen_.front()].x;
  return sense_ * (initial_gap_ - gap) / geometry_.net_length;
}

CurveRow UniaxialTest::measure() const {
  CurveRow r;
  const Particles& p = sim_.particles();
  r.time = sim_.time();
  r.steps = sim_.steps();
  r.strain_axial = platen_strain();
  const StrainFit fit = fit_strain(initial_, p.position, interior_);
  const double load = -sense_;  // tension-positive strains to the loading sense
  r.strain_axial_fit = load * fit.axial();
  r.strain_lateral = load * fit.lateral();
  // The specimen pushes the low platen towards -x in compression, the high one towards +x.
  r.reaction_low = -sense_ * sim_.group_force(platen_low_x).x;
  r.reaction_high = sense_ * sim_.group_force(platen_high_x).x;
  r.stress_axial = 0.5 * (r.reaction_low + r.reaction_high) / geometry_.area;
  r.kinetic_energy = sim_.energy().kinetic;
  r.elastic_energy = sim_.energy().elastic;
  r.broken_tensile = sim_.failures().tensile;
  r.broken_shear = sim_.failures().shear;
  r.contacts = sim_.active_contacts();
  return r;
}

void UniaxialTest::take_row(const Hooks& hooks) {
  // The energies come from a force evaluation: request them and take one more step.
  sim_.request_energy();
  sim_.set_velocity_ramp(ramp_at(sim_.time()));
  sim_.step();
  sim_.gather_positions();  // the strain fit sees every DE (several ranks); a snapshot gathers the rest
  const CurveRow row = measure();
  curve_.push_back(row);
  advance_mark(next_row_strain_, row.strain_axial, row_every_);
  if (row.stress_axial > peak_stress_) {
    peak_stress_ = row.stress_axial;
    peak_row_ = curve_.size() - 1;
  }
  if (row.strain_axial >= max_strain_)
    stop_reason_ = StopReason::max_strain;
  else if (kind_ != TestKind::elastic && peak_stress_ > 0 && curve_.size() - 1 > peak_row_ &&
           row.stress_axial < post_peak_ratio_ * peak_stress_)
    stop_reason_ = StopReason::post_peak;
  if (hooks.row) hooks.row(*this, row);
  const bool vtk_due = row.strain_axial >= next_vtk_strain_;
  advance_mark(next_vtk_strain_, row.strain_axial, vtk_every_);
  if ((vtk_due || finished()) && hooks.snapshot) {
    sim_.gather_particles(false);  // the first rank writes it
    hooks.snapshot(*this, row.strain_axial);
  }
}

bool UniaxialTest::advance(std::uint64_t max_steps, const Hooks& hooks) {
  if (curve_.empty() && !finished()) take_row(hooks);
  for (std::uint64_t n = 0; n < max_steps && !finished(); ++n) {
    // The caller checkpoints at this step's end; ranks agree on a signal in the caller, by chunks.
    if (!sim_.domain().distributed() && interrupt_signal() != 0) break;
    sim_.set_velocity_ramp(ramp_at(sim_.time()));
    sim_.step();
    if (platen_strain() >= next_row_strain_) take_row(hooks);
  }
  return finished();
}

TestResult UniaxialTest::result(const QuasiStaticLimits& limits) const {
  TestResult r;
  r.kind = kind_;
  r.stop_reason = stop_reason_;
  const std::size_t n = curve_.size();
  std::vector<double> strain(n), strain_fit(n), lateral(n), stress(n);
  for (std::size_t k = 0; k < n; ++k) {
    strain[k] = curve_[k].strain_axial;
    strain_fit[k] = curve_[k].strain_axial_fit;
    lateral[k] = curve_[k].strain_lateral;
    stress[k] = curve_[k].stress_axial;
  }
  const PeakResult peak = find_peak(strain, stress);
  r.peak_stress = peak.stress;
  r.peak_strain = peak.strain;
  if (kind_ == TestKind::compression) r.ductility_D05 = peak.ductility_D05;
  const ElasticFit fit = fit_elastic(strain_fit, lateral, stress, elastic_window_[0], elastic_window_[1]);
  r.young_modulus = fit.young_modulus;
  r.poisson_ratio = fit.poisson_ratio;
  r.fit_stress_low = fit.stress_low;
  r.fit_stress_high = fit.stress_high;
  r.fit_points = fit.points;
  r.young_modulus_platen = fit_elastic(strain, lateral, stress, elastic_window_[0], elastic_window_[1]).young_modulus;
  if (kind_ == TestKind::tension && r.young_modulus_platen > 0) {  // the platen strain over the net length
    const FractureEnergy g = fracture_energy(strain, stress, r.young_modulus_platen, geometry_.net_length);
    r.post_peak_work = g.energy;
    r.post_peak_end_stress = g.end_stress;
    // What the links dissipated in cracking, free of the energy a snap-back gives to the damping.
    r.fracture_energy = sim_.dissipated_energy() / geometry_.area;
  }

  // The quasi-static window: the pre-peak rows from limits.window x peak on; for the elastic test,
  // whose last row is its peak, the rows of its fit window.
  const bool elastic = kind_ == TestKind::elastic;
  const double low = (elastic ? elastic_window_[0] : limits.window) * peak.stress;
  const double high = elastic ? elastic_window_[1] * peak.stress : peak.stress;
  for (std::size_t k = 0; k < peak.index; ++k) {
    const CurveRow& row = curve_[k];
    if (row.stress_axial < low || row.stress_axial > high) continue;
    if (row.elastic_energy > 0) r.max_kinetic_ratio = std::max(r.max_kinetic_ratio, row.kinetic_energy / row.elastic_energy);
    const double mean = 0.5 * (row.reaction_low + row.reaction_high);
    r.max_reaction_difference = std::max(r.max_reaction_difference, std::abs(row.reaction_low - row.reaction_high) / mean);
  }
  r.quasi_static_window = elastic ? fmt::format("rows of the fit window, stress in [{:g}, {:g}] x peak", elastic_window_[0],
                                                elastic_window_[1])
                                  : fmt::format("pre-peak rows with stress >= {:g} peak", limits.window);
  r.quasi_static = r.max_kinetic_ratio <= limits.kinetic_ratio && r.max_reaction_difference <= limits.reaction_difference;
  r.quasi_static_limits = limits;
  r.broken_tensile = sim_.failures().tensile;
  r.broken_shear = sim_.failures().shear;
  r.links = sim_.link_count();
  r.contacts_created = sim_.contacts_created();
  r.steps = sim_.steps();
  r.time_step = sim_.time_step();
  r.simulated_time = sim_.time();
  r.strain_rate = rate_;
  r.strain_fit_particles = static_cast<std::size_t>(std::count(interior_.begin(), interior_.end(), 1));
  return r;
}

namespace {

// Every field of a curve row, listed once for the checkpoint's writing and reading alike.
constexpr double CurveRow::*row_reals[] = {&CurveRow::time,           &CurveRow::strain_axial,   &CurveRow::strain_lateral,
                                          &CurveRow::strain_axial_fit, &CurveRow::stress_axial,  &CurveRow::reaction_low,
                                          &CurveRow::reaction_high,   &CurveRow::kinetic_energy, &CurveRow::elastic_energy};
constexpr std::uint64_t CurveRow::*row_counts[] = {&CurveRow::steps, &CurveRow::broken_tensile, &CurveRow::broken_shear,
                                                   &CurveRow::contacts};

}  // namespace

nlohmann::json UniaxialTest::lab_state() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const CurveRow& r : curve_) {
    nlohmann::json row = nlohmann::json::array();
    for (auto field : row_reals) row.push_back(r.*field);
    for (auto field : row_counts) row.push_back(r.*field);
    rows.push_back(std::move(row));
  }
  nlohmann::json snaps = nlohmann::json::array();
  for (const auto& [t, file] : snapshots_) snaps.push_back({t, file});
  return {{"test", to_string(kind_)}, {"curve", rows}, {"snapshots", snaps}, {"next_row_strain", next_row_strain_},
          {"next_vtk_strain", next_vtk_strain_}, {"peak_stress", peak_stress_}, {"peak_row", peak_row_},
          {"stop_reason", enum_name(stop_reason_)}};
}

void UniaxialTest::restore_lab_state(const nlohmann::json& s) {
  try {
    if (s.at("test").get<std::string>() != to_string(kind_))
      throw RunError(fmt::format("the checkpoint is of a {} test, not {}", s.at("test").get<std::string>(),
                                 to_string(kind_)));
    curve_.clear();
    for (const auto& a : s.at("curve")) {
      CurveRow r;
      std::size_t k = 0;
      for (auto field : row_reals) r.*field = a.at(k++).get<double>();
      for (auto field : row_counts) r.*field = a.at(k++).get<std::uint64_t>();
      curve_.push_back(r);
    }
    snapshots_.clear();
    for (const auto& a : s.at("snapshots")) snapshots_.emplace_back(a.at(0).get<double>(), a.at(1).get<std::string>());
    next_row_strain_ = s.at("next_row_strain");
    next_vtk_strain_ = s.at("next_vtk_strain");
    peak_stress_ = s.at("peak_stress");
    peak_row_ = s.at("peak_row");
    const std::string reason = s.at("stop_reason").get<std::string>();
    const std::optional<StopReason> known = enum_from_name<StopReason>(reason);
    if (!known) throw nlohmann::json::other_error::create(501, "unknown stop_reason '" + reason + "'", nullptr);
    stop_reason_ = *known;
  } catch (const nlohmann::json::exception& e) {
    throw RunError(fmt::format("the checkpoint's lab state is unreadable ({}): rerun without --resume", e.what()));
  }
}

}  // namespace cdem
