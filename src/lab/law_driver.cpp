#include "lab/law_driver.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

#include "laws/models.hpp"

namespace cdem {
namespace {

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

template <class M>
void drive_model(const LawCase& law, const std::function<void(const LawRow&)>& sink) {
  const bool cohesive = law.link == LawLink::cohesive;
  if (cohesive && !M::bonded)
    throw InputError(fmt::format("{}: link = cohesive: the {} model has no cohesive links; use link: contact",
                                 law.file, M::name));
  const double contact_distance = law.radius_a + law.radius_b;
  const double start_distance = contact_distance + law.gap;
  const typename M::Constants c = cohesive ? M::link_constants(law.radius_a, law.radius_b, start_distance, law.material)
                                           : M::contact_constants(law.radius_a, law.radius_b, law.material);
  const typename M::Settings s = M::settings(law.material);
  typename M::History h = cohesive ? M::link_history() : typename M::History{};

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
    row.shear_force = act.shear_force;
    row.rolling_moment = act.rolling_moment;
    row.state = M::state_names[M::state(h)];
    row.damage = M::damage(c, s, h);
    return row;
  };
  sink(record(M::evaluate(k, c, s, h)));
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
      const LawRow& r = record(M::evaluate(k, c, s, h));
      check_finite(r, n);
      sink(r);
    }
  }
}

}  // namespace

void drive_law(const LawCase& law, const std::function<void(const LawRow&)>& sink) {
  if (!InteractionModels::visit(law.material.model, [&](auto model) { drive_model<decltype(model)>(law, sink); }))
    throw InputError(fmt::format("{}: material.model = {}: no such interaction model; expected one of {}", law.file,
                                 law.material.model, InteractionModels::names()));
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
                     r.state, r.damage + 0.0);
}

std::string law_csv(const std::vector<LawRow>& rows) {
  std::string out = law_csv_header();
  for (const LawRow& r : rows) out += law_csv_row(r);
  return out;
}

}  // namespace cdem
