// A specimen between two DE platens moving along x at opposite velocities (docs/model.md 2).
#pragma once
#include <string>

#include "assembly/assembly.hpp"
#include "lab/test_config.hpp"
#include "solver/simulation.hpp"

namespace cdem {

enum class LoadDirection { compression, tension };

enum class TestKind { compression, tension, elastic };
TestKind test_kind(const std::string& name);  // "compression" | "tension" | "elastic"
const char* to_string(TestKind kind);
inline LoadDirection direction_of(TestKind kind) {
  return kind == TestKind::tension ? LoadDirection::tension : LoadDirection::compression;
}

struct UniaxialGeometry {
  double net_length;  // between the inner faces of the platen layers, m
  double area;        // cross-section normal to x, m^2
};

UniaxialGeometry uniaxial_geometry(const Assembly& assembly, double platen_thickness);

// The test's strain rate (1/s): test.strain_rate; test.strain_rate_tension for tension when given;
// test.strain_rate_elastic for the elastic test when given, else quasi_static_elastic_rate.
double strain_rate(const LabCase& c, const Assembly& assembly, TestKind kind);

// The elastic test's default rate: the kinetic energy of the imposed straining, rho rate^2 L^3 A / 24
// (the linear velocity field over the net length L), stays below `kinetic_ratio` x the elastic energy
// E eps^2 A L / 2 from the first strain of the fit window on (eps = elastic_test_window low x elastic_max_strain),
// with a factor 2 to spare in energy: rate = eps sqrt(12 E kinetic_ratio / (2 rho L^2)).
double quasi_static_elastic_rate(const LabCase& c, double net_length, double kinetic_ratio = 1e-3);

// The solver over the assembly: DE density = concrete density / compactness (docs/model.md 2), the
// platens at +-strain_rate * net_length / 2 along x; by test.platen_lateral, lateral motion free with
// the links within a platen dropped and rotation held (frictionless), lateral motion and rotation
// free with those links kept (free), or both held (fixed): CHOICE of docs/model.md 2. ranks: the MPI
// ranks that share it, the parts of a recursive coordinate bisection (solver/bisection.hpp); one when null.
Simulation make_uniaxial_simulation(const Assembly& assembly, const LabCase& c, LoadDirection direction,
                                    double strain_rate, std::shared_ptr<const Communicator> ranks = nullptr);
// The same from an assembly nothing else needs: its links are freed once the solver's are built
// from them, the rest once the particles are, before the solver starts (its peak of memory then
// holds none of the assembly; `assembly` is left empty).
Simulation make_uniaxial_simulation(Assembly&& assembly, const LabCase& c, LoadDirection direction, double strain_rate,
                                    std::shared_ptr<const Communicator> ranks = nullptr);

SolverOptions solver_options(const SolverConfig& config, const Assembly& assembly);

}  // namespace cdem
