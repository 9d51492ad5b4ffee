#include "lab/uniaxial_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace cdem {

double quasi_static_elastic_rate(const LabCase& c, double net_length, double kinetic_ratio) {
  const double strain = c.test.elastic_test_window[0] * c.test.elastic_max_strain;
  return strain * std::sqrt(6 * c.material.young_modulus * kinetic_ratio / c.material.density) / net_length;
}

double strain_rate(const LabCase& c, const Assembly& a, TestKind kind) {
  const TestConfig& t = c.test;
  switch (kind) {
    case TestKind::compression: return t.strain_rate;
    case TestKind::tension: return t.strain_rate_tension.value_or(t.strain_rate);
    case TestKind::elastic:
      return t.strain_rate_elastic ? *t.strain_rate_elastic
                                   : quasi_static_elastic_rate(c, uniaxial_geometry(a, c.specimen.platen_thickness).net_length);
  }
  return t.strain_rate;
}

UniaxialGeometry uniaxial_geometry(const Assembly& a, double platen_thickness) {
  const double length = a.box_max.x - a.box_min.x;
  // Volume over length: the cross-section of a prism or a cylinder alike.
  return {length - 2 * platen_thickness, a.specimen_volume / length};
}

SolverOptions solver_options(const SolverConfig& config, const Assembly& a) {
  const auto& r = a.spheres.radius;
  const double r_mean = std::accumulate(r.begin(), r.end(), 0.0) / static_cast<double>(r.size());
  SolverOptions o;
  o.local_damping = config.local_damping;
  o.time_step_safety = config.time_step_safety;
  o.verlet_skin = config.verlet_skin * r_mean;
  o.adaptive_threads = config.adaptive_threads;
  return o;
}

namespace {

// consumed: the same assembly as `a`, whose parts are freed as soon as they are taken (or null).
Simulation uniaxial_simulation(const Assembly& a, const LabCase& c, LoadDirection direction, double strain_rate,
                               std::shared_ptr<const Communicator> ranks, Assembly* consumed) {
  const double length = a.box_max.x - a.box_min.x;
  const bool has_low = std::count(a.group.begin(), a.group.end(), platen_low_x) > 0;
  const bool has_high = std::count(a.group.begin(), a.group.end(), platen_high_x) > 0;
  if (!(2 * c.specimen.platen_thickness < length) || !has_low || !has_high)
    throw InputError(fmt::format("{}: specimen.platen_thickness = {} m: each end of the {:.4g} m specimen needs a "
                                 "layer of DEs and a specimen between them; expected 0 < 2 x thickness < {:.4g} m "
                                 "with DEs in both layers", c.file, c.specimen.platen_thickness, length, length));
  const std::shared_ptr<const InteractionModel> model = make_interaction_model(c.material);
  Domain domain;
  if (ranks && ranks->size() > 1) domain = Domain::bisected(ranks, a.spheres.centre);
  // A frictionless platen is a set of pistons: its DEs are not linked to each other, so that the
  // layer, which is not strained along x, cannot hold back the specimen's lateral expansion.
  const bool pistons = c.test.platen_lateral == PlatenLateral::frictionless;
  const auto kept = [&](const std::array<std::uint32_t, 2>& l) {
    const bool within_a_platen = a.group[l[0]] != 0 && a.group[l[0]] == a.group[l[1]];
    return (domain.owns(l[0]) || domain.owns(l[1])) && !(pistons && within_a_platen);  // owns: another rank's never held here
  };
  InteractionList links(model->layout());
  links.reserve(static_cast<std::size_t>(std::count_if(a.links.begin(), a.links.end(), kept)));  // no slack
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    const std::uint32_t i = a.links[k][0], j = a.links[k][1];
    if (!kept(a.links[k])) continue;
    model->add_link(links, i, j, a.spheres.radius[i], a.spheres.radius[j], a.link_distance[k]);
  }
  if (consumed) release_links(*consumed);
  // The particles after the links, so that the assembly's links and the solver's are not both
  // held beside them.
  const double rho = c.material.density / a.compactness;
  Particles p;
  p.reserve(a.spheres.size());
  for (std::size_t i = 0; i < a.spheres.size(); ++i) p.add(a.spheres.centre[i], a.spheres.radius[i], rho, a.group[i]);
  // Quasi-static runs only: inertia scaling, the rotational counterpart of density scaling.
  p.rotational_inertia_scale = c.solver.rotational_inertia_scale;

  const double speed = 0.5 * strain_rate * uniaxial_geometry(a, c.specimen.platen_thickness).net_length;
  const SolverOptions options = solver_options(c.solver, a);
  if (consumed) *consumed = Assembly{};
  const double sign = direction == LoadDirection::compression ? 1.0 : -1.0;
  VelocityGroup low, high;
  low.velocity = {sign * speed, 0, 0};
  high.velocity = {-sign * speed, 0, 0};
  const bool fixed = c.test.platen_lateral == PlatenLateral::fixed;  // a rough platen: no lateral slip, no rotation
  for (VelocityGroup* g : {&low, &high}) {
    g->prescribe[1] = g->prescribe[2] = fixed;
    g->fix_rotation = fixed || pistons;  // a piston that rolled would leave its few links as the weak plane in tension
  }
  return Simulation(std::move(p), std::move(links), c.material, options, {low, high}, std::move(domain));
}

}  // namespace

Simulation make_uniaxial_simulation(const Assembly& a, const LabCase& c, LoadDirection direction, double strain_rate,
                                    std::shared_ptr<const Communicator> ranks) {
  return uniaxial_simulation(a, c, direction, strain_rate, std::move(ranks), nullptr);
}

Simulation make_uniaxial_simulation(Assembly&& a, const LabCase& c, LoadDirection direction, double strain_rate,
                                    std::shared_ptr<const Communicator> ranks) {
  return uniaxial_simulation(a, c, direction, strain_rate, std::move(ranks), &a);
}

}  // namespace cdem
