#include "lab/law_driver.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

#include "laws/cohesive_normal.hpp"
#include "laws/interaction_law.hpp"
#include "laws/stiffness.hpp"

namespace cdem {
namespace {

double interaction_damage(const InteractionHistory& h, const InteractionConstants& c, const LawSettings& s) {
  switch (h.state) {
    case InteractionState::intact:
    case InteractionState::damaged:
      return cohesive_damage(h.max_opening, c.normal_stiffness, s.tension_cutoff * c.interaction_area, s.softening);
    case InteractionState::broken: return 1.0;
    default: return 0.0;
  }
}

// A force that overflowed (an extreme motion or modulus) would write nan into law.csv: stop instead.
void check_finite(const LawRow& row, std::size_t segment) {
  const bool finite = std::isfinite(row.normal_force) && std::isfinite(norm(row.shear_force)) &&
                      std::isfinite(norm(row.rolling_moment)) && std::isfinite(row.damage);
  if (!finite)
    throw RunError(fmt::format("law: at step {} (path segment {}), the interaction's force or moment is not finite "
                               "(Fn = {}, |Fs| = {}, |M| = {}): the motion or the material's moduli overflow; give "
                               "smaller increments or moduli",
                               row.step, segment, row.normal_force, norm(row.shear_force), norm(row.rolling_moment)));
}

}  // namespace

void drive_law(const LawCase& law, const std::function<void(const LawRow&)>& sink) {
  const bool cohesive = law.link == "cohesive";
  const double contact_distance = law.radius_a + law.radius_b;
  const double start_distance = contact_distance + law.gap;
  const InteractionConstants c = interaction_constants(law.radius_a, law.radius_b,
                                                       cohesive ? start_distance : contact_distance, law.material);
  const LawSettings s = law_settings(law.material);
  InteractionHistory h;
  h.state = cohesive ? InteractionState::intact : InteractionState::none;

  // The driver's clock: one unit per increment, so that velocity * dt is the increment itself.
  constexpr double dt = 1.0;
  PairKinematics k;
  k.position_b = {start_distance, 0, 0};
  k.radius_a = law.radius_a;
  k.radius_b = law.radius_b;
  k.dt = dt;
  LawRow row;
  auto record = [&](const PairActions& act) {
    row.displacement_b = k.position_b - Vec3{start_distance, 0, 0};
    row.normal_force = act.normal_force;
    row.shear_force = h.shear_force;
    row.rolling_moment = act.rolling_moment;
    row.state = h.state;
    row.damage = interaction_damage(h, c, s);
    return row;
  };
  sink(record(evaluate_interaction(k, c, s, h)));
  for (std::size_t n = 0; n < law.path.size(); ++n) {
    const LawSegment& seg = law.path[n];
    const Vec3 du = seg.translate_b / seg.steps, da = seg.rotate_a / seg.steps, db = seg.rotate_b / seg.steps;
    for (int i = 0; i < seg.steps; ++i) {
      k.position_b += du;
      k.velocity_b = du / dt;
      k.angular_velocity_a = da / dt;
      k.angular_velocity_b = db / dt;
      row.rotation_a += da;
      row.rotation_b += db;
      ++row.step;
      const LawRow& r = record(evaluate_interaction(k, c, s, h));
      check_finite(r, n);
      sink(r);
    }
  }
}

std::vector<LawRow> drive_law(const LawCase& law) {
  std::vector<LawRow> rows;
  drive_law(law, [&](const LawRow& r) { rows.push_back(r); });
  return rows;
}

std::string law_csv_header() { return "step,ux,uy,uz,rax,ray,raz,rbx,rby,rbz,fn,fsx,fsy,fsz,mx,my,mz,state,damage\n"; }

std::string law_csv_row(const LawRow& r) {
  // + 0.0 turns -0 (from -Kn * 0) into 0: the file compares as text too.
  auto v3 = [](const Vec3& v) { return fmt::format("{:.12g},{:.12g},{:.12g}", v.x + 0.0, v.y + 0.0, v.z + 0.0); };
  return fmt::format("{},{},{},{},{:.12g},{},{},{},{:.12g}\n", r.step, v3(r.displacement_b), v3(r.rotation_a),
                     v3(r.rotation_b), r.normal_force + 0.0, v3(r.shear_force), v3(r.rolling_moment),
                     to_string(r.state), r.damage + 0.0);
}

std::string law_csv(const std::vector<LawRow>& rows) {
  std::string out = law_csv_header();
  for (const LawRow& r : rows) out += law_csv_row(r);
  return out;
}

}  // namespace cdem
