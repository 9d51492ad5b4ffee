#include "calibration/evaluator.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calibration/ensemble.hpp"
#include "core/read_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "lab/checkpoint.hpp"
#include "lab/test_outputs.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {

namespace {

Measured measured_of(const TestResult& r) {
  Measured m;
  m.young_modulus = r.young_modulus;
  m.poisson_ratio = r.poisson_ratio;
  m.peak_stress = r.peak_stress;
  m.peak_strain = r.peak_strain;
  m.ductility_D05 = r.ductility_D05;
  m.fracture_energy = r.fracture_energy;
  m.post_peak_work = r.post_peak_work;
  m.steps = r.steps;
  m.quasi_static = r.quasi_static;
  m.stop_reason = r.stop_reason;
  return m;
}

std::optional<double> optional_number(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<double>();
}

}  // namespace

nlohmann::ordered_json material_json(const Material& m) {
  nlohmann::ordered_json j;
  j["model"] = m.model;
  j["young_modulus"] = m.young_modulus;
  j["poisson_ratio"] = m.poisson_ratio;
  j["density"] = m.density;
  j["micro_macro"] = {{"alpha", m.micro_macro.alpha}, {"beta", m.micro_macro.beta}, {"gamma", m.micro_macro.gamma}};
  if (m.stiffness_ratio) j["stiffness_ratio"] = *m.stiffness_ratio;
  j["tension_cutoff"] = m.tension_cutoff;
  j["cohesion"] = m.cohesion;
  j["softening"] = m.softening;
  if (m.softening_regularisation != SofteningRegularisation::none) {  // absent: the keys of earlier calibrations hold
    j["softening_regularisation"] = std::string(enum_name(m.softening_regularisation));
    j["softening_reference_length"] = m.softening_reference_length;
  }
  j["friction_angle_cohesive"] = m.friction_angle_cohesive;
  j["friction_angle_contact"] = m.friction_angle_contact;
  j["mtl"] = {{"enabled", m.mtl.enabled}, {"beta_r", m.mtl.beta_r}, {"eta", m.mtl.eta},
              {"frame", m.mtl.frame == RollingFrame::carried ? "carried" : "paper_literal"}};
  return j;
}

nlohmann::ordered_json measured_json(const Measured& m) {
  nlohmann::ordered_json j;
  j["young_modulus"] = m.young_modulus;
  j["poisson_ratio"] = m.poisson_ratio;
  j["peak_stress"] = m.peak_stress;
  j["peak_strain"] = m.peak_strain;
  j["ductility_D05"] = m.ductility_D05 ? nlohmann::ordered_json(*m.ductility_D05) : nlohmann::ordered_json();
  j["fracture_energy"] = m.fracture_energy ? nlohmann::ordered_json(*m.fracture_energy) : nlohmann::ordered_json();
  j["post_peak_work"] = m.post_peak_work ? nlohmann::ordered_json(*m.post_peak_work) : nlohmann::ordered_json();
  j["steps"] = m.steps;
  j["quasi_static"] = m.quasi_static;
  j["stop_reason"] = std::string(enum_name(m.stop_reason));
  if (m.members > 1 && m.spread) {
    const MeasuredSpread& sd = *m.spread;
    j["members"] = m.members;
    const auto opt = [](const std::optional<double>& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(); };
    j["sd"] = {{"young_modulus", sd.young_modulus}, {"poisson_ratio", sd.poisson_ratio}, {"peak_stress", sd.peak_stress},
               {"peak_strain", sd.peak_strain}, {"ductility_D05", opt(sd.ductility_D05)},
               {"fracture_energy", opt(sd.fracture_energy)}, {"post_peak_work", opt(sd.post_peak_work)}};
  }
  return j;
}

Evaluator::Evaluator(const Case& base, std::vector<SpecimenPacking> packings, std::vector<std::uint64_t> seeds,
                     std::string out_dir, std::string identity, int max_runs, bool resume)
    : base_(base), packings_(std::move(packings)), seeds_(std::move(seeds)), members_(static_cast<int>(packings_.size())),
      dir_(std::move(out_dir) + "/evaluations"), identity_(std::move(identity)), max_runs_(max_runs), resume_(resume) {
  if (packings_.empty() || packings_.size() != seeds_.size())
    throw std::invalid_argument("Evaluator: one packing per seed, at least one");
  ensure_directory(dir_);
}

Evaluator::Evaluator(const Case& base, SpecimenPacking packing, std::string out_dir, std::string identity, int max_runs,
                     bool resume)
    : Evaluator(base, [&] {
        std::vector<SpecimenPacking> one;
        one.push_back(std::move(packing));
        return one;
      }(), {base.specimen.seed}, std::move(out_dir), std::move(identity), max_runs, resume) {}

void Evaluator::use_members(int count) {
  if (count < 1 || count > packing_count())
    throw std::invalid_argument(fmt::format("Evaluator::use_members: {} of {} packings", count, packing_count()));
  members_ = count;
}

Measured Evaluator::run_member(int member, const std::string& key, const std::string& stage, const Material& material,
                               TestKind kind, std::optional<double> stop_after_peak, double& wall_seconds, bool& reused) {
  const std::string path = dir_ + "/" + key + ".json";
  reused = false;
  if (resume_ && std::filesystem::exists(path)) {
    try {
      const auto j = nlohmann::json::parse(read_file(path));
      const auto& m = j.at("measured");
      Measured r;
      r.young_modulus = m.at("young_modulus");
      r.poisson_ratio = m.at("poisson_ratio");
      r.peak_stress = m.at("peak_stress");
      r.peak_strain = m.at("peak_strain");
      r.ductility_D05 = optional_number(m, "ductility_D05");
      r.fracture_energy = optional_number(m, "fracture_energy");
      r.post_peak_work = optional_number(m, "post_peak_work");
      r.steps = m.at("steps");
      r.quasi_static = m.at("quasi_static");
      r.stop_reason = enum_from_name<StopReason>(m.value("stop_reason", std::string())).value_or(StopReason::running);
      wall_seconds = j.at("wall_seconds");
      reused = true;
      return r;
    } catch (const nlohmann::json::exception& x) {
      throw InputError(fmt::format("{}: unreadable evaluation ({}): delete it, or rerun without --resume", path, x.what()));
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  Case c = base_;
  c.material = material;
  c.specimen.seed = seeds_[static_cast<std::size_t>(member)];
  if (stop_after_peak) c.test.post_peak_stress_ratio = *stop_after_peak;
  const SpecimenBuild b = assemble_specimen(packings_[static_cast<std::size_t>(member)]);
  UniaxialTest test(b.assembly, c, kind);
  while (!test.advance(1u << 20, {}))
    if (const int sig = interrupt_signal())
      throw Interrupted(sig, fmt::format("calibrate: interrupted during run {} ({} test, seed {}): the {} finished "
                                         "evaluations are kept in {}; continue with the same command and --resume",
                                         done_.size() + 1, to_string(kind), c.specimen.seed, done_.size(), dir_));
  const Measured r = measured_of(test.result());
  write_file_atomically(dir_ + "/" + key + ".curve.csv", curve_csv(test.curve()));
  wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::ordered_json j;
  j["key"] = key;
  j["stage"] = stage;
  j["test"] = to_string(kind);
  j["seed"] = c.specimen.seed;
  j["material"] = material_json(material);
  j["measured"] = measured_json(r);
  j["wall_seconds"] = wall_seconds;
  write_file_atomically(path, j.dump(2) + "\n");
  return r;
}

Evaluation Evaluator::run(const std::string& stage, const Material& material, TestKind kind,
                          std::optional<double> stop_after_peak) {
  // JSON numbers round-trip exactly: the key changes with any bit of any value. The first seed's
  // test has the key of a one-packing calibration's.
  std::string text = identity_ + "\ntest " + to_string(kind);
  if (stop_after_peak) text += fmt::format("\nstop after the peak at {}", nlohmann::json(*stop_after_peak).dump());
  const auto mj = material_json(material);
  for (const auto& [k, v] : mj.items()) text += "\n" + k + " " + v.dump();
  std::vector<std::string> member_keys;
  for (int m = 0; m < members_; ++m)
    member_keys.push_back(fmt::format("{:016x}", fingerprint_of(m == 0 ? text : fmt::format("{}\nseed {}", text, seeds_[m]))));
  const std::string key =
      members_ == 1 ? member_keys.front() : fmt::format("{:016x}", fingerprint_of(fmt::format("{}\nmembers {}", text, members_)));
  for (const Evaluation& e : done_)  // the same test asked twice (a stage confirming the previous one's point)
    if (e.key == key) {
      Evaluation again = e;
      again.repeated = true;
      return again;
    }
  if (static_cast<int>(done_.size()) >= max_runs_)
    throw RunCapReached(fmt::format("calibration.max_runs = {} evaluations reached before the targets", max_runs_));

  Evaluation e;
  e.stage = stage;
  e.kind = kind;
  e.material = material;
  e.key = key;
  e.member_keys = member_keys;
  e.stop_after_peak = stop_after_peak;
  bool any_run = false, all_read_back = true;  // of the members not taken from an earlier evaluation
  for (int m = 0; m < members_; ++m) {
    double seconds = 0;
    bool reused = false;
    // A member an earlier evaluation ran (the first seed's, from a one-packing stage) is taken from it.
    const Measured* known = nullptr;
    for (const Evaluation& d : done_)
      for (std::size_t k = 0; k < d.member_keys.size() && !known; ++k)
        if (d.member_keys[k] == member_keys[static_cast<std::size_t>(m)]) known = &d.members[k];
    if (known) {
      e.members.push_back(*known);
      continue;
    }
    e.members.push_back(run_member(m, member_keys[static_cast<std::size_t>(m)], stage, material, kind, stop_after_peak,
                                   seconds, reused));
    e.wall_seconds += seconds;
    any_run = true;
    all_read_back = all_read_back && reused;
  }
  e.reused = any_run && all_read_back;
  e.measured = ensemble_mean(e.members);
  done_.push_back(std::move(e));
  return done_.back();
}

}  // namespace cdem
