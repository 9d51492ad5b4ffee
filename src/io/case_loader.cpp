// load_case: the case file of DESIGN.md "Case file", checked key by key.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/case.hpp"
#include "io/material_section.hpp"
#include "io/yaml_schema.hpp"

namespace cdem {

namespace {

using yaml::Range;

// A path in the case, taken relative to the case file's folder (absolute paths stay as they are).
std::string resolve(const std::string& case_file, const std::string& file) {
  const std::filesystem::path p = std::filesystem::path(case_file).parent_path() / file;
  return p.lexically_normal().string();
}

SpecimenConfig read_specimen(yaml::Map m, const std::string& case_file) {
  SpecimenConfig s;
  m.get("shape", s.shape, {"box", "cylinder", "mesh", "packing"});
  m.get("size", s.size, Range::gt(0));
  m.get("diameter", s.diameter, Range::gt(0));
  m.get("height", s.height, Range::gt(0));
  if (m.get("file", s.file)) {
    if (s.file.empty()) m.fail("file", "expected a file name, got ''");
    s.file = resolve(case_file, s.file);
  }
  m.get("tets_per_width", s.tets_per_width, Range::ge(1));
  m.get("element_size", s.element_size, Range::gt(0));
  if (m.get("box_mesh", s.box_mesh, {"structured", "unstructured"}) && s.shape != "box")
    m.fail("box_mesh", fmt::format("applies to shape box only (this specimen's shape is {}): remove the key", s.shape));
  if (m.get("mesh_jitter", s.mesh_jitter, Range::in("[]", 0, 0.15)) && (s.shape != "box" || s.box_mesh != "structured"))
    m.fail("mesh_jitter", "applies to the structured box mesh only (shape: box, box_mesh: structured): remove the key");
  m.get("radius_ratio", s.radius_ratio, Range::ge(1));
  m.get("target_compactness", s.target_compactness, Range::in("[)", 0, 1));
  m.get("platen_thickness", s.platen_thickness, Range::ge(0));
  m.get("coordination", s.coordination, Range::gt(0));
  m.get("coordination_over", s.coordination_over, {"interior", "all"});
  m.get("skin", s.skin, {"bare", "linked"});
  m.get("seed", s.seed);
  m.done();

  if (s.shape == "mesh" || s.shape == "packing") {
    const char* what = s.shape == "mesh" ? "a Gmsh mesh or geometry file" : "a CSV file of x,y,z,r";
    if (s.file.empty()) m.fail("file", fmt::format("missing: shape {} needs {}", s.shape, what));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(s.file, ec))
      m.fail("file", fmt::format("expected {}, but '{}' is not a file (paths are relative to the case file's folder)",
                                 what, s.file));
  }
  return s;
}

TestConfig read_test(yaml::Map m) {
  TestConfig t;
  m.get("type", t.types, {"compression", "tension", "elastic"});
  m.get("strain_rate", t.strain_rate, Range::gt(0));
  m.get("strain_rate_tension", t.strain_rate_tension, Range::gt(0));
  m.get("strain_rate_elastic", t.strain_rate_elastic, Range::gt(0));
  m.get("ramp_strain", t.ramp_strain, Range::ge(0));
  m.get("initial_velocity_field", t.initial_velocity_field);
  m.get("platen_lateral", t.platen_lateral, {"free", "fixed"});
  m.get("elastic_max_strain", t.elastic_max_strain, Range::gt(0));
  m.get("elastic_window", t.elastic_window, Range::in("[]", 0, 1));
  m.get("elastic_test_window", t.elastic_test_window, Range::in("[]", 0, 1));
  yaml::Map stop = m.section("stop");
  stop.get("post_peak_stress_ratio", t.post_peak_stress_ratio, Range::in("()", 0, 1));
  stop.get("post_peak_stress_ratio_tension", t.post_peak_stress_ratio_tension, Range::in("()", 0, 1));
  stop.get("max_strain", t.max_strain, Range::gt(0));
  stop.done();
  for (const auto& [key, window] : {std::pair{"elastic_window", t.elastic_window},
                                     std::pair{"elastic_test_window", t.elastic_test_window}})
    if (!(window[0] < window[1]))
      m.fail(key, fmt::format("expected [low, high] with low < high (fractions of the peak stress), got [{}, {}]",
                              window[0], window[1]));
  if (t.ramp_strain >= t.max_strain)
    m.fail("ramp_strain", fmt::format("expected a ramp shorter than stop.max_strain = {}, got {}", t.max_strain,
                                      t.ramp_strain));
  m.done();
  return t;
}

TargetsConfig read_targets(yaml::Map m) {
  TargetsConfig t;
  m.get("young_modulus", t.young_modulus, Range::gt(0));
  m.get("poisson_ratio", t.poisson_ratio, Range::in("[)", 0, 0.5));
  m.get("compressive_strength", t.compressive_strength, Range::gt(0));
  m.get("tensile_strength", t.tensile_strength, Range::gt(0));
  m.get("ductility_D05", t.ductility_D05, Range::gt(0));
  m.get("fracture_energy", t.fracture_energy, Range::gt(0));
  m.get("peak_strain", t.peak_strain, Range::gt(0));
  m.done();
  return t;
}

// A [low, high] pair with 0 < low < high.
void read_bounds(yaml::Map& m, const char* key, std::array<double, 2>& out) {
  if (m.get(key, out, Range::gt(0)) && !(out[0] < out[1]))
    m.fail(key, fmt::format("expected [low, high] with low < high, got [{}, {}]", out[0], out[1]));
}

CalibrationConfig read_calibration(yaml::Map m, const TargetsConfig& targets) {
  CalibrationConfig c;
  if (!m.get("stages", c.stages, {"elastic", "strength", "ductility"})) {
    c.stages = {"elastic", "strength"};
    if (targets.ductility_D05) c.stages.push_back("ductility");
  }
  yaml::Map tol = m.section("tolerance");
  const Range fraction = Range::in("()", 0, 1);
  tol.get("young_modulus", c.tolerance_young_modulus, fraction);
  tol.get("poisson_ratio", c.tolerance_poisson_ratio, fraction);
  tol.get("compressive_strength", c.tolerance_compressive_strength, fraction);
  tol.get("tensile_strength", c.tolerance_tensile_strength, fraction);
  tol.get("fracture_energy", c.tolerance_fracture_energy, fraction);
  tol.get("ductility_D05", c.tolerance_ductility_D05, fraction);
  tol.done();
  if (m.get("stiffness_ratios", c.stiffness_ratios, Range::in("[]", 0, 1))) {
    std::vector<double> k = c.stiffness_ratios;
    std::sort(k.begin(), k.end());
    if (std::unique(k.begin(), k.end()) - k.begin() < 3)
      m.fail("stiffness_ratios", "expected at least 3 distinct values of Ks/Kn in [0, 1] (the paper's Fig. 8 uses 0 to 1)");
  }
  yaml::Map bounds = m.section("bounds");
  read_bounds(bounds, "tension_cutoff", c.bounds_tension_cutoff);
  read_bounds(bounds, "cohesion", c.bounds_cohesion);
  read_bounds(bounds, "softening", c.bounds_softening);
  read_bounds(bounds, "eta", c.bounds_eta);
  bounds.done();
  m.get("max_runs", c.max_runs, Range::ge(1));
  m.done();
  return c;
}

OutputConfig read_output(yaml::Map m) {
  OutputConfig o;
  m.get("vtk_every_strain", o.vtk_every_strain, Range::gt(0));
  m.get("curve_every_strain", o.curve_every_strain, Range::gt(0));
  m.get("progress_every_seconds", o.progress_every_seconds, Range::ge(0));
  m.get("checkpoint_every_seconds", o.checkpoint_every_seconds, Range::ge(0));
  m.done();
  return o;
}

SolverConfig read_solver(yaml::Map m) {
  SolverConfig s;
  m.get("local_damping", s.local_damping, Range::in("[)", 0, 1));
  m.get("time_step_safety", s.time_step_safety, Range::in("(]", 0, 1));
  m.get("verlet_skin", s.verlet_skin, Range::gt(0));
  m.get("rotational_inertia_scale", s.rotational_inertia_scale, Range::in("[]", 1, 1000));
  m.done();
  return s;
}

}  // namespace

Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  const yaml::Document doc(path, "case", overrides);
  yaml::Map root = doc.root();
  yaml::Map specimen = root.section("specimen");
  yaml::Map material = root.section("material");
  yaml::Map test = root.section("test");
  yaml::Map targets = root.section("targets");
  yaml::Map calibration = root.section("calibration");
  yaml::Map output = root.section("output");
  yaml::Map solver = root.section("solver");
  root.done();  // a misspelt section first: its keys would otherwise be silently ignored

  Case c;
  c.file = path;
  c.specimen = read_specimen(specimen, path);
  c.material = read_material(material);
  c.test = read_test(test);
  c.targets = read_targets(targets);
  c.calibration = read_calibration(calibration, c.targets);
  c.output = read_output(output);
  c.solver = read_solver(solver);
  return c;
}

}  // namespace cdem
