#include "calibration/ensemble.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>

namespace cdem {

namespace {

struct Moments {
  double mean = 0, sd = 0;
};

Moments moments(const std::vector<Measured>& ms, const std::function<double(const Measured&)>& field) {
  Moments m;
  for (const Measured& x : ms) m.mean += field(x);
  m.mean /= static_cast<double>(ms.size());
  if (ms.size() < 2) return m;
  double squares = 0;
  for (const Measured& x : ms) squares += (field(x) - m.mean) * (field(x) - m.mean);
  m.sd = std::sqrt(squares / static_cast<double>(ms.size() - 1));
  return m;
}

// An optional quantity: its moments when every member has it.
void optional_moments(const std::vector<Measured>& ms, std::optional<double> Measured::*field, Measured& mean,
                      MeasuredSpread& spread, std::optional<double> MeasuredSpread::*spread_field) {
  for (const Measured& x : ms)
    if (!(x.*field)) return;
  const Moments m = moments(ms, [&](const Measured& x) { return *(x.*field); });
  mean.*field = m.mean;
  spread.*spread_field = m.sd;
}

}  // namespace

Measured ensemble_mean(const std::vector<Measured>& members) {
  if (members.empty()) throw std::invalid_argument("ensemble_mean: no member");
  if (members.size() == 1) return members.front();
  Measured out;
  MeasuredSpread spread;
  const auto take = [&](double Measured::*field, double MeasuredSpread::*spread_field) {
    const Moments m = moments(members, [&](const Measured& x) { return x.*field; });
    out.*field = m.mean;
    spread.*spread_field = m.sd;
  };
  take(&Measured::young_modulus, &MeasuredSpread::young_modulus);
  take(&Measured::poisson_ratio, &MeasuredSpread::poisson_ratio);
  take(&Measured::peak_stress, &MeasuredSpread::peak_stress);
  take(&Measured::peak_strain, &MeasuredSpread::peak_strain);
  optional_moments(members, &Measured::ductility_D05, out, spread, &MeasuredSpread::ductility_D05);
  optional_moments(members, &Measured::fracture_energy, out, spread, &MeasuredSpread::fracture_energy);
  optional_moments(members, &Measured::post_peak_work, out, spread, &MeasuredSpread::post_peak_work);
  out.stop_reason = StopReason::post_peak;
  for (const Measured& x : members) {
    out.steps += x.steps;
    out.quasi_static = out.quasi_static && x.quasi_static;
    if (out.stop_reason == StopReason::post_peak) out.stop_reason = x.stop_reason;
  }
  out.members = static_cast<int>(members.size());
  out.spread = spread;
  return out;
}

std::vector<std::uint64_t> ensemble_seeds(std::uint64_t first_seed, int count) {
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < count; ++k) seeds.push_back(first_seed + static_cast<std::uint64_t>(k));
  return seeds;
}

}  // namespace cdem
