// The virtual tests of a calibration: one specimen packed once, linked again for each set of local
// parameters, each test run in-process by the lab (UniaxialTest). Every evaluation is kept in
// DIR/evaluations/<key>.json, the key a fingerprint of the case, the test and every material value,
// so that a resumed calibration reads back what it already ran and takes the same path, bit for bit.
#pragma once
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "input/case.hpp"
#include "lab/specimen.hpp"
#include "lab/uniaxial_setup.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {

// What a calibration reads of a test.
struct Measured {
  double young_modulus = 0, poisson_ratio = 0;  // Pa, -
  double peak_stress = 0, peak_strain = 0;      // Pa, -
  std::optional<double> ductility_D05;          // compression
  std::optional<double> fracture_energy;        // tension: the links' cracking dissipation per area, J/m^2
  std::optional<double> post_peak_work;         // tension: the curve's post-peak work on the crack opening, J/m^2
  std::uint64_t steps = 0;
  bool quasi_static = true;
  StopReason stop_reason = StopReason::running;
};

struct Evaluation {
  std::string stage;   // identification, elastic, strength, ductility
  TestKind kind = TestKind::elastic;
  Material material;
  Measured measured;
  double wall_seconds = 0;  // of the run that computed it (also when read back)
  bool reused = false;      // read back from an earlier run of the calibration
  bool repeated = false;    // this calibration asked for it before (returned without a new test)
  std::optional<double> stop_after_peak;  // a compression stopped early (its peak only)
  std::string key;
};

// The cap on the number of tests was reached.
class RunCapReached : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Evaluator {
 public:
  // `identity` is the text that identifies the case (program version, case text, overrides).
  Evaluator(const Case& base, SpecimenPacking packing, std::string out_dir, std::string identity, int max_runs,
            bool resume);

  // Runs (or reads back) the test of `kind` with `material`; throws RunCapReached beyond max_runs.
  // `stop_after_peak`: stop a compression test once its stress falls below this fraction of the
  // peak (0.9: the peak is passed, D0.5 not reached), instead of the case's post_peak_stress_ratio.
  Evaluation run(const std::string& stage, const Material& material, TestKind kind,
                 std::optional<double> stop_after_peak = std::nullopt);
  // The curve.csv of an evaluation (docs/design.md's columns).
  std::string curve_path(const Evaluation& e) const { return dir_ + "/" + e.key + ".curve.csv"; }

  const std::vector<Evaluation>& evaluations() const { return done_; }
  const Case& base() const { return base_; }
  const SpecimenPacking& packing() const { return packing_; }

 private:
  Case base_;
  SpecimenPacking packing_;
  std::string dir_, identity_;
  int max_runs_;
  bool resume_;
  std::vector<Evaluation> done_;
};

// Every value of a material (JSON numbers round-trip exactly), for keys and for calibration.json.
nlohmann::ordered_json material_json(const Material& m);
nlohmann::ordered_json measured_json(const Measured& m);

}  // namespace cdem
