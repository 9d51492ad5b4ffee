// One quasi-static uniaxial virtual test (docs/model.md 2): the specimen between its two DE platens,
// loaded along x at a constant strain rate, measured at regular strain intervals, stopped after the
// peak or at a maximum strain. It owns its Simulation; the caller decides when to write outputs
// and checkpoints (the hooks), so the same object serves `cdem run`, resume and the tests.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "assembly/assembly.hpp"
#include "lab/test_config.hpp"
#include "lab/uniaxial_setup.hpp"
#include "solver/simulation.hpp"

namespace cdem {


// One row of the curve. Strains and stress are positive in the loading sense (compression positive in
// the compression test, tension positive in the tension test), so lateral strains are negative in both.
struct CurveRow {
  double time = 0;              // s
  double strain_axial = 0;      // platen gap change / net length
  double strain_lateral = 0;    // least-squares fit over the interior DEs (mean of y and z)
  double strain_axial_fit = 0;  // the same fit's axial strain (cross-check of strain_axial)
  double stress_axial = 0;      // mean platen reaction / cross-section, Pa
  double reaction_low = 0, reaction_high = 0;  // axial reaction on each platen, positive in the loading sense, N
  double kinetic_energy = 0, elastic_energy = 0;  // J
  std::uint64_t steps = 0, broken_tensile = 0, broken_shear = 0, contacts = 0;
  std::uint64_t broken_links() const { return broken_tensile + broken_shear; }
};

struct QuasiStaticLimits {
  double kinetic_ratio = 1e-3;        // Ek / Ee (docs/model.md 2 "Quasi-static checks")
  double reaction_difference = 0.02;  // |R_low - R_high| / mean R
  double window = 0.5;                // checked on the pre-peak rows with stress >= window x peak
};

// Why a test stopped (running: it has not).
enum class StopReason : std::uint8_t { running, post_peak, max_strain };
template <>
struct EnumNames<StopReason> {
  static constexpr std::array<std::string_view, 3> names = {"running", "post_peak", "max_strain"};
};

struct TestResult {
  TestKind kind = TestKind::compression;
  StopReason stop_reason = StopReason::running;
  double young_modulus = 0, poisson_ratio = 0;  // from the interior fit
  double young_modulus_platen = 0;              // the same window against the platen strain
  double fit_stress_low = 0, fit_stress_high = 0;  // the stress window of the fit, Pa
  std::size_t fit_points = 0;
  double peak_stress = 0, peak_strain = 0;
  std::optional<double> ductility_D05;  // compression, when the curve fell to 0.5 peak
  std::optional<double> fracture_energy;  // tension: the links' cracking dissipation per area, J/m^2 (laws/energy.hpp)
  std::optional<double> post_peak_work;   // tension: the curve's post-peak work on the crack opening per area,
                                          // J/m^2 (lab/measurements.hpp); with a snap-back it holds the damping's share
  double post_peak_end_stress = 0;        // the curve's last stress / peak: the tail beyond is not in post_peak_work
  std::uint64_t broken_tensile = 0, broken_shear = 0, links = 0, contacts_created = 0;
  double max_kinetic_ratio = 0, max_reaction_difference = 0;  // over the quasi-static window
  bool quasi_static = true;
  std::string quasi_static_window;  // which rows the indicators cover
  QuasiStaticLimits quasi_static_limits;
  std::uint64_t steps = 0;
  double time_step = 0, simulated_time = 0, strain_rate = 0;
  std::size_t strain_fit_particles = 0;
};

class UniaxialTest {
 public:
  struct Hooks {
    std::function<void(const UniaxialTest&, const CurveRow&)> row;  // after each new curve row
    std::function<void(UniaxialTest&, double strain)> snapshot;  // at each ParaView snapshot strain
  };

  // ranks: the MPI ranks that share the test (every rank builds it alike); one when null.
  UniaxialTest(const Assembly& assembly, const LabCase& c, TestKind kind,
               std::shared_ptr<const Communicator> ranks = nullptr);

  // Runs until the test stops or `max_steps` more steps have run; returns finished().
  bool advance(std::uint64_t max_steps, const Hooks& hooks);
  bool finished() const { return stop_reason_ != StopReason::running; }

  TestKind kind() const { return kind_; }
  const Simulation& simulation() const { return sim_; }
  Simulation& simulation() { return sim_; }
  const std::vector<CurveRow>& curve() const { return curve_; }
  double strain_rate() const { return rate_; }
  double max_strain() const { return max_strain_; }
  double peak_stress() const { return peak_stress_; }
  double platen_strain() const;  // now, from the platen gap
  const std::vector<std::pair<double, std::string>>& snapshots() const { return snapshots_; }
  void add_snapshot(double time, std::string file) { snapshots_.emplace_back(time, std::move(file)); }
  std::vector<double> damage() const { return sim_.particle_damage(); }
  const std::vector<Vec3>& initial_positions() const { return initial_; }

  // E, nu, peak, D0.5, failure counts, quasi-static indicators. Throws RunError when the curve is too
  // short for the elastic fit.
  TestResult result(const QuasiStaticLimits& limits = {}) const;

  // Everything the lab adds to the Simulation's own state, for a checkpoint (exact doubles).
  nlohmann::json lab_state() const;
  void restore_lab_state(const nlohmann::json& state);

 private:
  CurveRow measure() const;
  void take_row(const Hooks& hooks);
  double ramp_at(double time) const;

  Simulation sim_;
  TestKind kind_;
  UniaxialGeometry geometry_;
  double rate_, ramp_time_, max_strain_, post_peak_ratio_, row_every_, vtk_every_;
  std::array<double, 2> elastic_window_;
  double sense_;  // +1 compression, -1 tension: platen velocities and reaction signs
  std::vector<Vec3> initial_;
  std::vector<std::uint8_t> interior_;
  std::vector<std::uint32_t> low_platen_, high_platen_;
  double initial_gap_ = 0;
  std::vector<CurveRow> curve_;
  std::vector<std::pair<double, std::string>> snapshots_;
  double next_row_strain_ = 0, next_vtk_strain_ = 0, peak_stress_ = 0;
  std::size_t peak_row_ = 0;
  StopReason stop_reason_ = StopReason::running;
};

}  // namespace cdem
