// The case file and the law file (docs/design.md), as plain structs with their defaults. The defaults
// are documented once, in README.md ("Case file"); keep both in step.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "laws/material.hpp"

namespace cdem {

struct SpecimenConfig {
  std::string shape = "box";                    // box | cylinder | mesh | packing
  std::array<double, 3> size{0.45, 0.20, 0.20};  // box: x (loading axis), y, z; m
  double diameter = 0.16;                       // cylinder, m
  double height = 0.32;                         // cylinder (along x), m
  std::string file;                             // mesh or packing file, resolved against the case folder
  double tets_per_width = 4;                    // mesh density across the smallest width
  std::optional<double> element_size;           // m; overrides tets_per_width when given
  std::string box_mesh = "structured";          // box: structured (a grid of cells of six tets) | unstructured
  double mesh_jitter = 0;                       // structured box: nodes moved by up to this fraction of a cell,
                                                // drawn from the seed (geometry/grid_jitter.hpp)
  double radius_ratio = 3;                      // rmax / rmin
  double target_compactness = 0.615;            // densification stops at this DE volume / specimen volume (0: none);
                                                // 0.615 gives the paper's reference prism (about 8 600 DEs at 0.60)
  double platen_thickness = 0.025;              // m, DEs within this distance of each x end
  double coordination = 12;                     // target mean number of links per counted DE
  std::string coordination_over = "interior";   // interior (DEs deeper than 2 rmax from the surface) | all
  std::string skin = "bare";                    // bare | linked: two skin DEs (nearer the surface than 2 rmax) are
                                                // also linked when within both their own Z-th nearest neighbours
  std::uint64_t seed = 1;
  double max_particles = 2e6;                   // a mesh whose packing is estimated above this is refused
};

struct TestConfig {
  std::vector<std::string> types{"compression"};  // compression | tension | elastic, run in this order
  double strain_rate = 0.05;                      // 1/s, platens at +-rate*L/2
  std::optional<double> strain_rate_tension;      // 1/s, the tension test's rate when it differs
  std::optional<double> strain_rate_elastic;      // 1/s, the elastic test's; default: slow enough for Ek/Ee <= 1e-3
                                                  // over its fit window (lab/uniaxial_setup.hpp)
  double ramp_strain = 1.0e-5;                    // platen speed ramped from 0 over this axial strain
  bool initial_velocity_field = true;             // start the DEs on the linear velocity profile (as YADE setSpeeds)
  std::string platen_lateral = "free";            // free (lubricated) | fixed (lateral translation and rotation held)
  double post_peak_stress_ratio = 0.3;            // stop when stress < ratio * peak after the peak
  std::optional<double> post_peak_stress_ratio_tension;  // the tension test's, when it differs
  double max_strain = 0.01;                       // stop at this axial strain
  double elastic_max_strain = 1.0e-4;             // the elastic test's only stop
  std::array<double, 2> elastic_window{0.1, 0.4};  // compression, tension: E and nu fitted where |stress| is in this
                                                   // fraction of the peak
  std::array<double, 2> elastic_test_window{0.2, 0.8};  // the elastic test's, a fraction of its final stress
};

struct TargetsConfig {
  std::optional<double> young_modulus, poisson_ratio, compressive_strength, tensile_strength, ductility_D05;
  std::optional<double> fracture_energy;  // J/m^2, the tensile G_F
  std::optional<double> peak_strain;      // in compression; reported by calibrate, not calibrated
};

// `cdem calibrate` (the calibration section of a case; `cdem run` ignores it).
struct CalibrationConfig {
  std::vector<std::string> stages;  // elastic, strength, ductility; default: elastic and strength, and
                                    // ductility when targets.ductility_D05 is given
  // Relative tolerances on the targets.
  double tolerance_young_modulus = 0.01, tolerance_poisson_ratio = 0.01;
  double tolerance_compressive_strength = 0.01, tolerance_tensile_strength = 0.01;
  double tolerance_fracture_energy = 0.10, tolerance_ductility_D05 = 0.10;
  std::vector<double> stiffness_ratios{0, 0.2, 0.4, 0.6, 0.8, 1.0};  // Ks/Kn of the elastic identification
  // Bounds of the free parameters: [low, high].
  std::array<double, 2> bounds_tension_cutoff{0.3e6, 30e6}, bounds_cohesion{0.3e6, 300e6};
  std::array<double, 2> bounds_softening{0.5, 60}, bounds_eta{0.5, 60};
  int max_runs = 60;  // virtual tests in all, the κ sweep included
};

struct OutputConfig {
  double vtk_every_strain = 5.0e-4;       // a .vtu snapshot at every such axial strain (and at the peak and the end)
  double curve_every_strain = 5.0e-6;     // a curve row at every such axial strain
  double progress_every_seconds = 10;     // a progress line on stderr (0: none)
  double checkpoint_every_seconds = 300;  // wall time between two checkpoints (0: none)
};

struct SolverConfig {
  double local_damping = 0.2;      // Cundall lambda_d (docs/model.md 1.8, 2)
  double time_step_safety = 0.6;   // s (a fraction, no unit) of the critical step, rotation included
  double verlet_skin = 0.1;        // contact-detection skin, as a fraction of the mean radius
  double rotational_inertia_scale = 1;  // the DEs' I = (2/5) m R^2 times this: a larger rotational inertia
                                        // lengthens the time step the MTL's rolling stiffness sets
  bool adaptive_threads = true;  // fewer threads while other processes hold cores (the results are the same)
};

struct Case {
  std::string file;  // the case file, as given
  SpecimenConfig specimen;
  Material material;
  TestConfig test;
  TargetsConfig targets;
  CalibrationConfig calibration;
  OutputConfig output;
  SolverConfig solver;
};

// One segment of a law path: the total motion, applied in `steps` equal increments.
struct LawSegment {
  Vec3 translate_b;  // m
  Vec3 rotate_a;     // rad, rotation vector
  Vec3 rotate_b;     // rad
  int steps = 1;
};

struct LawCase {
  std::string file;
  double radius_a = 0.006, radius_b = 0.006, gap = 0;  // m
  std::string link = "cohesive";                       // cohesive | contact
  Material material;
  std::vector<LawSegment> path;  // `repeat` blocks already expanded, in order
};

// Parse and validate; `overrides` are "key.path=value" strings (--set), applied before validation.
// Throws InputError naming the file, the line, the key and what was expected.
Case load_case(const std::string& path, const std::vector<std::string>& overrides = {});
LawCase load_law_case(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace cdem
