#include "lab/test_outputs.hpp"

#include <fmt/format.h>

#include <cmath>

#include "assembly/fabric.hpp"
#include "io/atomic_file.hpp"
#include "io/vtk_writer.hpp"

namespace cdem {

std::string curve_csv(const std::vector<CurveRow>& curve) {
  std::string out = "time,strain_axial,strain_lateral,stress_axial,kinetic_energy,broken_links\n";
  for (const CurveRow& r : curve)
    out += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{}\n", r.time, r.strain_axial, r.strain_lateral,
                       r.stress_axial, r.kinetic_energy, r.broken_links());
  return out;
}

std::string monitor_csv(const std::vector<CurveRow>& curve) {
  std::string out = "step,time,strain_axial,strain_axial_fit,strain_lateral,stress_axial,reaction_low,reaction_high,"
                    "reaction_difference,kinetic_energy,elastic_energy,kinetic_ratio,broken_tensile,broken_shear,"
                    "contacts\n";
  for (const CurveRow& r : curve) {
    const double mean = 0.5 * (r.reaction_low + r.reaction_high);
    const double difference = mean != 0 ? (r.reaction_low - r.reaction_high) / mean : 0.0;
    const double ratio = r.elastic_energy > 0 ? r.kinetic_energy / r.elastic_energy : 0.0;
    out += fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{:.9g},{:.9g},{:.6g},{},{},{}\n",
                       r.steps, r.time, r.strain_axial, r.strain_axial_fit, r.strain_lateral, r.stress_axial,
                       r.reaction_low, r.reaction_high, difference, r.kinetic_energy, r.elastic_energy, ratio,
                       r.broken_tensile, r.broken_shear, r.contacts);
  }
  return out;
}

void write_snapshot(const std::string& dir, UniaxialTest& test) {
  const Particles& p = test.simulation().particles();
  const std::vector<double> damage = test.damage();
  std::vector<double> group(p.group.begin(), p.group.end());
  std::vector<Vec3> displacement(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) displacement[i] = p.position[i] - p.initial_position[i];
  VtuFields fields;
  fields.scalars = {{"radius", &p.radius}, {"damage", &damage}, {"group", &group}};
  fields.vectors = {{"displacement", &displacement}, {"velocity", &p.velocity}};
  const std::string name = fmt::format("damage_{:04d}.vtu", test.snapshots().size());
  const bool writes = test.simulation().domain().rank() == 0;  // every rank gathered the damage above
  if (writes) write_file_atomically(dir + "/" + name, particles_vtu(p.position, fields));
  test.add_snapshot(test.simulation().time(), name);
  if (writes) write_file_atomically(dir + "/damage.pvd", pvd_collection(test.snapshots()));
}

std::string quasi_static_warning(const TestResult& r) {
  const char* key = r.kind == TestKind::elastic ? "test.strain_rate_elastic"
                    : r.kind == TestKind::tension ? "test.strain_rate_tension"
                                                  : "test.strain_rate";
  return fmt::format("not quasi-static over the {}: largest Ek/Ee {:.3g} (limit {:g}), largest platen reaction "
                     "difference {:.3g} % (limit {:g} %); lower {} (it was {:g} /s)",
                     r.quasi_static_window, r.max_kinetic_ratio, r.quasi_static_limits.kinetic_ratio,
                     100 * r.max_reaction_difference, 100 * r.quasi_static_limits.reaction_difference, key, r.strain_rate);
}

nlohmann::ordered_json result_json(const TestResult& r, double wall_seconds) {
  nlohmann::ordered_json j;
  j["young_modulus"] = r.young_modulus;
  j["poisson_ratio"] = r.poisson_ratio;
  j["peak_stress"] = r.peak_stress;
  j["peak_strain"] = r.peak_strain;
  if (r.kind == TestKind::compression)
    j["ductility_D05"] = r.ductility_D05 ? nlohmann::ordered_json(*r.ductility_D05) : nlohmann::ordered_json();
  if (r.kind == TestKind::tension) {
    j["fracture_energy"] = r.fracture_energy ? nlohmann::ordered_json(*r.fracture_energy) : nlohmann::ordered_json();
    j["post_peak_work"] = r.post_peak_work ? nlohmann::ordered_json(*r.post_peak_work) : nlohmann::ordered_json();
    j["post_peak_end_stress"] = r.post_peak_end_stress;
  }
  j["steps"] = r.steps;
  j["wall_seconds"] = wall_seconds;
  j["stop_reason"] = enum_name(r.stop_reason);
  j["young_modulus_platen"] = r.young_modulus_platen;
  j["elastic_fit"] = {{"stress_low", r.fit_stress_low}, {"stress_high", r.fit_stress_high}, {"points", r.fit_points},
                      {"strain", "least-squares fit over the interior DEs"}, {"particles", r.strain_fit_particles}};
  j["broken_links"] = {{"tensile", r.broken_tensile}, {"shear", r.broken_shear}, {"of", r.links}};
  j["contacts_created"] = r.contacts_created;
  j["quasi_static"] = {{"ok", r.quasi_static}, {"max_kinetic_to_elastic", r.max_kinetic_ratio},
                       {"max_platen_reaction_difference", r.max_reaction_difference},
                       {"window", r.quasi_static_window}};
  if (!r.quasi_static) j["quasi_static"]["warning"] = quasi_static_warning(r);
  j["strain_rate"] = r.strain_rate;
  j["time_step"] = r.time_step;
  j["simulated_time"] = r.simulated_time;
  return j;
}

nlohmann::ordered_json specimen_json(const SpecimenBuild& b) {
  const Assembly& a = b.assembly;
  const auto& r = a.spheres.radius;
  double r_min = r.front(), r_max = r.front(), r_sum = 0;
  for (double v : r) r_min = std::min(r_min, v), r_max = std::max(r_max, v), r_sum += v;
  nlohmann::ordered_json j;
  j["n_particles"] = a.spheres.size();
  j["n_links"] = a.links.size();
  j["coordination"] = a.coordination;
  j["coordination_interior"] = a.coordination_interior;
  j["coordination_over"] = enum_name(a.coordination_over);
  j["interior_particles"] = a.interior_particles;
  nlohmann::ordered_json profile = nlohmann::ordered_json::array();
  for (const CoordinationBand& band : a.coordination_profile)
    profile.push_back({{"distance_from", band.from},
                       {"distance_to", std::isfinite(band.to) ? nlohmann::ordered_json(band.to) : nlohmann::ordered_json()},
                       {"n_particles", band.particles},
                       {"coordination", band.coordination}});
  j["coordination_profile"] = profile;
  j["lambda"] = a.lambda;
  j["compactness"] = a.compactness;
  j["specimen_volume"] = a.specimen_volume;
  j["radius_min"] = r_min;
  j["radius_max"] = r_max;
  j["radius_mean"] = r_sum / static_cast<double>(r.size());
  const auto e = fabric_eigenvalues(a);
  j["fabric_eigenvalues"] = {e[0], e[1], e[2]};
  nlohmann::ordered_json seconds = nlohmann::ordered_json::object();
  for (const auto& [stage, t] : b.seconds) seconds[stage] = t;
  j["seconds"] = seconds;
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (const PackingStage& st : b.packing_stages)
    stages.push_back({{"stage", st.name}, {"n_particles", st.count}, {"compactness", st.compactness}});
  j["packing_stages"] = stages;
  return j;
}

}  // namespace cdem
