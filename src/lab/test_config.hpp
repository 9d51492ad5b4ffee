// The settings of the virtual lab (case sections `test`, `output`, `solver`), and what a virtual test
// needs of a case (LabCase). The input stage parses them.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "geometry/specimen_config.hpp"
#include "laws/material.hpp"

namespace cdem {

// The platens' lateral condition (docs/model.md 2 "Platens"): frictionless (each platen DE slides on
// its own without rolling: the platen DEs are not linked to each other), free (a linked layer of DEs
// free to slide and rotate) or fixed (lateral translation and rotation held).
enum class PlatenLateral : std::uint8_t { free, fixed, frictionless };
template <>
struct EnumNames<PlatenLateral> {
  static constexpr std::array<std::string_view, 3> names = {"free", "fixed", "frictionless"};
};

struct TestConfig {
  std::vector<std::string> types{"compression"};  // compression | tension | elastic, run in this order
  double strain_rate = 0.05;                      // 1/s, platens at +-rate*L/2
  std::optional<double> strain_rate_tension;      // 1/s, the tension test's rate when it differs
  std::optional<double> strain_rate_elastic;      // 1/s, the elastic test's; default: slow enough for Ek/Ee <= 1e-3
                                                  // over its fit window (lab/uniaxial_setup.hpp)
  double ramp_strain = 1.0e-5;                    // platen speed ramped from 0 over this axial strain
  bool initial_velocity_field = true;             // start the DEs on the linear velocity profile (as YADE setSpeeds)
  PlatenLateral platen_lateral = PlatenLateral::frictionless;
  double post_peak_stress_ratio = 0.3;            // stop when stress < ratio * peak after the peak
  std::optional<double> post_peak_stress_ratio_tension;  // the tension test's, when it differs
  double max_strain = 0.01;                       // stop at this axial strain
  double elastic_max_strain = 1.0e-4;             // the elastic test's only stop
  std::array<double, 2> elastic_window{0.1, 0.4};  // compression, tension: E and nu fitted where |stress| is in this
                                                   // fraction of the peak
  std::array<double, 2> elastic_test_window{0.2, 0.8};  // the elastic test's, a fraction of its final stress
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

struct LabCase {
  std::string file;  // the case file, as given
  SpecimenConfig specimen;
  Material material;
  TestConfig test;
  OutputConfig output;
  SolverConfig solver;
};

}  // namespace cdem
