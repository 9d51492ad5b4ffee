#include "calibration/evaluator.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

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
  j["stop_reason"] = enum_name(m.stop_reason);
  return j;
}

Evaluator::Evaluator(const Case& base, SpecimenPacking packing, std::string out_dir, std::string identity, int max_runs,
                     bool resume)
    : base_(base), packing_(std::move(packing)), dir_(std::move(out_dir) + "/evaluations"), identity_(std::move(identity)),
      max_runs_(max_runs), resume_(resume) {
  ensure_directory(dir_);
}

Evaluation Evaluator::run(const std::string& stage, const Material& material, TestKind kind,
                          std::optional<double> stop_after_peak) {
  // JSON numbers round-trip exactly: the key changes with any bit of any value.
  std::string text = identity_ + "\ntest " + to_string(kind);
  if (stop_after_peak) text += fmt::format("\nstop after the peak at {}", nlohmann::json(*stop_after_peak).dump());
  const auto mj = material_json(material);
  for (const auto& [k, v] : mj.items()) text += "\n" + k + " " + v.dump();
  const std::string key = fmt::format("{:016x}", fingerprint_of(text));
  for (const Evaluation& e : done_)  // the same test asked twice (a stage confirming the previous one's point)
    if (e.key == key) {
      Evaluation again = e;
      again.repeated = true;
      return again;
    }
  if (static_cast<int>(done_.size()) >= max_runs_)
    throw RunCapReached(fmt::format("calibration.max_runs = {} tests reached before the targets", max_runs_));

  Evaluation e;
  e.stage = stage;
  e.kind = kind;
  e.material = material;
  e.key = key;
  e.stop_after_peak = stop_after_peak;
  const std::string path = dir_ + "/" + key + ".json";
  if (resume_ && std::filesystem::exists(path)) {
    try {
      const auto j = nlohmann::json::parse(read_file(path));
      const auto& m = j.at("measured");
      e.measured.young_modulus = m.at("young_modulus");
      e.measured.poisson_ratio = m.at("poisson_ratio");
      e.measured.peak_stress = m.at("peak_stress");
      e.measured.peak_strain = m.at("peak_strain");
      e.measured.ductility_D05 = optional_number(m, "ductility_D05");
      e.measured.fracture_energy = optional_number(m, "fracture_energy");
      e.measured.post_peak_work = optional_number(m, "post_peak_work");
      e.measured.steps = m.at("steps");
      e.measured.quasi_static = m.at("quasi_static");
      e.measured.stop_reason =
          enum_from_name<StopReason>(m.value("stop_reason", std::string())).value_or(StopReason::running);
      e.wall_seconds = j.at("wall_seconds");
      e.reused = true;
      done_.push_back(std::move(e));
      return done_.back();
    } catch (const nlohmann::json::exception& x) {
      throw InputError(fmt::format("{}: unreadable evaluation ({}): delete it, or rerun without --resume", path, x.what()));
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  Case c = base_;
  c.material = material;
  if (stop_after_peak) c.test.post_peak_stress_ratio = *stop_after_peak;
  const SpecimenBuild b = assemble_specimen(packing_);
  UniaxialTest test(b.assembly, c, kind);
  while (!test.advance(1u << 20, {}))
    if (const int sig = interrupt_signal())
      throw Interrupted(sig, fmt::format("calibrate: interrupted during run {} ({} test): the {} finished evaluations are "
                                         "kept in {}; continue with the same command and --resume",
                                         done_.size() + 1, to_string(kind), done_.size(), dir_));
  e.measured = measured_of(test.result());
  write_file_atomically(dir_ + "/" + key + ".curve.csv", curve_csv(test.curve()));
  e.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::ordered_json j;
  j["key"] = key;
  j["stage"] = stage;
  j["test"] = to_string(kind);
  j["material"] = mj;
  j["measured"] = measured_json(e.measured);
  j["wall_seconds"] = e.wall_seconds;
  write_file_atomically(path, j.dump(2) + "\n");
  done_.push_back(std::move(e));
  return done_.back();
}

}  // namespace cdem
