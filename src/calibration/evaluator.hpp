// The virtual tests of a calibration: one specimen per seed packed once, linked again for each set
// of local parameters, each test run in-process by the lab (UniaxialTest). An evaluation runs the
// test on the first `members` packings and returns their mean (calibration/ensemble.hpp). Every
// test is kept in DIR/evaluations/<key>.json, the key a fingerprint of the case, the seed, the test
// and every material value, so that a resumed calibration reads back what it already ran and takes
// the same path, bit for bit.
#pragma once
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration/measured.hpp"
#include "input/case.hpp"
#include "lab/specimen.hpp"
#include "lab/uniaxial_setup.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {

struct Evaluation {
  std::string stage;   // identification, elastic, strength, ductility
  TestKind kind = TestKind::elastic;
  Material material;
  Measured measured;
  double wall_seconds = 0;  // of the run that computed it (also when read back)
  bool reused = false;      // read back from an earlier run of the calibration
  bool repeated = false;    // this calibration asked for it before (returned without a new test)
  std::optional<double> stop_after_peak;  // a compression stopped early (its peak only)
  std::string key;                       // of the evaluation (its members' keys when it has one member)
  std::vector<std::string> member_keys;  // of each seed's test, in the order of the seeds
  std::vector<Measured> members;         // each seed's result (measured: their mean)
};

// The cap on the number of evaluations (parameter sets, calibration.max_runs) was reached.
class RunCapReached : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Evaluator {
 public:
  // `identity` is the text that identifies the case (program version, case text, overrides);
  // `packings` one per seed, `seeds` theirs (the first one's is the case's specimen.seed). All the
  // packings are members at first.
  Evaluator(const Case& base, std::vector<SpecimenPacking> packings, std::vector<std::uint64_t> seeds, std::string out_dir,
            std::string identity, int max_runs, bool resume);
  Evaluator(const Case& base, SpecimenPacking packing, std::string out_dir, std::string identity, int max_runs,
            bool resume);

  // How many of the packings (the first ones) an evaluation tests, from 1 to packing_count().
  void use_members(int count);
  int members() const { return members_; }
  int packing_count() const { return static_cast<int>(packings_.size()); }
  const std::vector<std::uint64_t>& seeds() const { return seeds_; }

  // Runs (or reads back) the test of `kind` with `material` on each member packing and returns their
  // mean; throws RunCapReached beyond max_runs evaluations.
  // `stop_after_peak`: stop a compression test once its stress falls below this fraction of the
  // peak (0.9: the peak is passed, D0.5 not reached), instead of the case's post_peak_stress_ratio.
  Evaluation run(const std::string& stage, const Material& material, TestKind kind,
                 std::optional<double> stop_after_peak = std::nullopt);
  // The curve.csv of an evaluation's first member (docs/design.md's columns).
  std::string curve_path(const Evaluation& e) const { return dir_ + "/" + e.member_keys.front() + ".curve.csv"; }

  const std::vector<Evaluation>& evaluations() const { return done_; }
  const Case& base() const { return base_; }
  const SpecimenPacking& packing() const { return packings_.front(); }

 private:
  // One seed's test: run, or read back with --resume.
  Measured run_member(int member, const std::string& key, const std::string& stage, const Material& material,
                      TestKind kind, std::optional<double> stop_after_peak, double& wall_seconds, bool& reused);

  Case base_;
  std::vector<SpecimenPacking> packings_;
  std::vector<std::uint64_t> seeds_;
  int members_ = 1;
  std::string dir_, identity_;
  int max_runs_;
  bool resume_;
  std::vector<Evaluation> done_;
};

// Every value of a material (JSON numbers round-trip exactly), for keys and for calibration.json.
nlohmann::ordered_json material_json(const Material& m);
nlohmann::ordered_json measured_json(const Measured& m);

}  // namespace cdem
