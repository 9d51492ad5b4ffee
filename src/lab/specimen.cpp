#include "lab/specimen.hpp"

#include <fmt/format.h>

#include <chrono>

#include "core/error.hpp"
#include "io/packing_csv.hpp"
#include "lab/specimen_mesh.hpp"

namespace cdem {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

AssemblyOptions assembly_options(const SpecimenConfig& s) {
  AssemblyOptions o;
  o.coordination = s.coordination;
  o.coordination_over = s.coordination_over == "all" ? CoordinationCount::all : CoordinationCount::interior;
  o.platen_thickness = s.platen_thickness;
  return o;
}

SpecimenBuild build_specimen(const Case& c) {
  SpecimenBuild b;
  AssemblyOptions options = assembly_options(c.specimen);
  SpherePacking packing;
  auto t0 = Clock::now();
  if (c.specimen.shape == "packing") {
    packing = read_packing_csv(c.specimen.file);
    b.seconds.emplace_back("read_packing", seconds_since(t0));
  } else {
    MeshedPacking m = pack_meshed_specimen(c.specimen, b.seconds);
    packing = std::move(m.packing);
    options.specimen_volume = m.volume;
    options.surface_distance = std::move(m.surface_distance);
    b.packing_stages = std::move(m.stats.stages);
  }
  t0 = Clock::now();
  b.assembly = assemble(packing, c.material, options);
  b.seconds.emplace_back("assembly", seconds_since(t0));
  return b;
}

}  // namespace cdem
