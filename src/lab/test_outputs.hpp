// What a virtual test writes (docs/design.md "Output files"): curve.csv, monitor.csv, the ParaView
// snapshots, result objects for summary.json. Every file goes through write_file_atomically.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/specimen.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {

// docs/design.md's curve.csv: time,strain_axial,strain_lateral,stress_axial,kinetic_energy,broken_links.
std::string curve_csv(const std::vector<CurveRow>& curve);
// The quasi-static and measurement diagnostics of every row (README "Outputs").
std::string monitor_csv(const std::vector<CurveRow>& curve);

// Writes DIR/damage_NNNN.vtu (radius, displacement, velocity, damage, group) and rewrites DIR/damage.pvd.
void write_snapshot(const std::string& dir, UniaxialTest& test);

// "not quasi-static over ...: largest Ek/Ee ..., lower test.strain_rate... (it was ...)".
std::string quasi_static_warning(const TestResult& r);

// The object of one test in summary.json (docs/design.md) and its extras; quasi_static.warning when
// the test failed its quasi-static indicators.
nlohmann::ordered_json result_json(const TestResult& r, double wall_seconds);

// The `specimen` object of summary.json, also packing_report.json of `cdem pack`.
nlohmann::ordered_json specimen_json(const SpecimenBuild& b);

}  // namespace cdem
