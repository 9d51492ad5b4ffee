// load_case: the case file of docs/design.md "Case file", checked key by key.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "input/case.hpp"
#include "input/material_section.hpp"
#include "input/yaml_schema.hpp"

namespace cdem {

namespace {

using yaml::Range;

// A path in the case, taken relative to the case file's folder (absolute paths stay as they are).
std::string resolve(const std::string& case_file, const std::string& file) {
  const std::filesystem::path p = std::filesystem::path(case_file).parent_path() / file;
  return p.lexically_normal().string();
}

// Keys that the shape does not use: refused rather than silently ignored.
void refuse_unused_keys(yaml::Map& m, const SpecimenConfig& s) {
  std::vector<const char*> unused;
  if (s.shape != SpecimenShape::box) unused.push_back("size");
  if (s.shape != SpecimenShape::cylinder) {
    unused.push_back("diameter");
    unused.push_back("height");
  }
  if (s.shape == SpecimenShape::packing)  // the spheres are given: nothing is meshed or packed
    for (const char* k : {"tets_per_width", "element_size", "radius_ratio", "target_compactness"})
      unused.push_back(k);
  if (s.shape != SpecimenShape::mesh && s.shape != SpecimenShape::packing) unused.push_back("file");
  for (const char* k : unused)
    if (m.has(k)) m.fail(k, fmt::format("does not apply to shape {}: remove the key", s.shape));
}

SpecimenConfig read_specimen(yaml::Map m, const std::string& case_file) {
  SpecimenConfig s;
  const Range length = Range::in("(]", 0, 1e3).in_units("m");
  m.get("shape", s.shape);
  m.get("size", s.size, length);
  m.get("diameter", s.diameter, length);
  m.get("height", s.height, length);
  if (m.get("file", s.file)) {
    if (s.file.empty()) m.fail("file", "expected a file name, got ''");
    s.file = resolve(case_file, s.file);
  }
  m.get("tets_per_width", s.tets_per_width, Range::in("[]", 1, 1000));
  m.get("element_size", s.element_size, length);
  if (m.get("box_mesh", s.box_mesh) && s.shape != SpecimenShape::box)
    m.fail("box_mesh", fmt::format("applies to shape box only (this specimen's shape is {}): remove the key", s.shape));
  if (m.get("mesh_jitter", s.mesh_jitter, Range::in("[]", 0, 0.15)) && (s.shape != SpecimenShape::box || s.box_mesh != BoxMesh::structured))
    m.fail("mesh_jitter", "applies to the structured box mesh only (shape: box, box_mesh: structured): remove the key");
  // rmax / rmin: the paper's 3; a wide ratio fills the voids with ever smaller DEs (the count grows
  // as the cube of the ratio) and the time step shrinks with rmin.
  m.get("radius_ratio", s.radius_ratio, Range::in("[]", 1, 10));
  m.get("target_compactness", s.target_compactness, Range::in("[)", 0, 1));
  m.get("platen_thickness", s.platen_thickness, Range::in("[)", 0, 1e3).in_units("m"));
  m.get("coordination", s.coordination, Range::in("(]", 0, 30));
  m.get("coordination_over", s.coordination_over);
  m.get("skin", s.skin);
  m.get("seed", s.seed);
  m.get("max_particles", s.max_particles, Range::ge(2));
  m.done();
  refuse_unused_keys(m, s);

  if (s.shape == SpecimenShape::mesh || s.shape == SpecimenShape::packing) {
    const char* what = s.shape == SpecimenShape::mesh ? "a Gmsh mesh or geometry file" : "a CSV file of x,y,z,r";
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
  // Quasi-static tests run at 1e-3 to 1 /s; above 100 /s a DE test is an impact, not a lab test.
  const Range rate = Range::in("(]", 0, 100).in_units("/s");
  m.get("strain_rate", t.strain_rate, rate);
  m.get("strain_rate_tension", t.strain_rate_tension, rate);
  m.get("strain_rate_elastic", t.strain_rate_elastic, rate);
  m.get("ramp_strain", t.ramp_strain, Range::in("[)", 0, 1));
  m.get("initial_velocity_field", t.initial_velocity_field);
  m.get("platen_lateral", t.platen_lateral);
  m.get("elastic_max_strain", t.elastic_max_strain, Range::in("(]", 0, 0.01));  // elastic: far below any peak
  m.get("elastic_window", t.elastic_window, Range::in("[]", 0, 1));
  m.get("elastic_test_window", t.elastic_test_window, Range::in("[]", 0, 1));
  yaml::Map stop = m.section("stop");
  stop.get("post_peak_stress_ratio", t.post_peak_stress_ratio, Range::in("()", 0, 1));
  stop.get("post_peak_stress_ratio_tension", t.post_peak_stress_ratio_tension, Range::in("()", 0, 1));
  stop.get("max_strain", t.max_strain, Range::in("(]", 0, 1));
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
  m.get("seeds", c.seeds, Range::in("[]", 1, 50));
  m.done();
  return c;
}

// Intervals against the longest test: a curve of at most kMaxRows rows and kMaxSnapshots .vtu files.
constexpr double kMaxRows = 1e6, kMaxSnapshots = 1e4;

OutputConfig read_output(yaml::Map m, const TestConfig& t) {
  OutputConfig o;
  double longest = 0;  // the largest strain a test of the case runs to
  for (const auto& type : t.types) longest = std::max(longest, type == "elastic" ? t.elastic_max_strain : t.max_strain);
  const Range seconds = Range::in("[]", 0, 1e7).in_units("s");
  if (m.get("vtk_every_strain", o.vtk_every_strain, Range::gt(0)) && longest / o.vtk_every_strain > kMaxSnapshots)
    m.fail("vtk_every_strain", fmt::format("expected a number >= {:g} (a test to strain {:g} would write more than {:g} "
                                           "snapshots), got {:g}", longest / kMaxSnapshots, longest, kMaxSnapshots,
                                           o.vtk_every_strain));
  if (m.get("curve_every_strain", o.curve_every_strain, Range::gt(0)) && longest / o.curve_every_strain > kMaxRows)
    m.fail("curve_every_strain", fmt::format("expected a number >= {:g} (a test to strain {:g} would take more than "
                                             "{:g} curve rows), got {:g}", longest / kMaxRows, longest, kMaxRows,
                                             o.curve_every_strain));
  m.get("progress_every_seconds", o.progress_every_seconds, seconds);
  m.get("checkpoint_every_seconds", o.checkpoint_every_seconds, seconds);
  m.done();
  return o;
}

SolverConfig read_solver(yaml::Map m) {
  SolverConfig s;
  m.get("local_damping", s.local_damping, Range::in("[)", 0, 1));
  m.get("time_step_safety", s.time_step_safety, Range::in("(]", 0, 1));
  m.get("verlet_skin", s.verlet_skin, Range::in("(]", 0, 1).in_units("mean radii"));
  m.get("rotational_inertia_scale", s.rotational_inertia_scale, Range::in("[]", 1, 1000));
  m.get("adaptive_threads", s.adaptive_threads);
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
  if (doc.tree().size() == 0)  // an empty file is a mistake more often than a wish for every default
    doc.fail(YAML::Mark::null_mark(), "",
             "the case is empty: give at least one section (specimen, material, test, ...); "
             "examples/c50_reference.yaml is a complete case");

  Case c;
  c.file = path;
  c.specimen = read_specimen(specimen, path);
  c.material = read_material(material);
  c.test = read_test(test);
  c.targets = read_targets(targets);
  c.calibration = read_calibration(calibration, c.targets);
  c.output = read_output(output, c.test);
  c.solver = read_solver(solver);
  return c;
}

}  // namespace cdem
