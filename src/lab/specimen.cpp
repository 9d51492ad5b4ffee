#include "lab/specimen.hpp"

#include <fmt/format.h>

#include <chrono>

#include "core/clock.hpp"
#include "core/error.hpp"
#include "io/packing_csv.hpp"
#include "lab/specimen_mesh.hpp"

namespace cdem {
namespace {


}  // namespace

AssemblyOptions assembly_options(const SpecimenConfig& s) {
  AssemblyOptions o;
  o.coordination = s.coordination;
  o.coordination_over = s.coordination_over == CoordinationCount::all ? CoordinationCount::all : CoordinationCount::interior;
  o.link_skin = s.skin == SkinLinks::linked;
  o.platen_thickness = s.platen_thickness;
  return o;
}

SpecimenPacking pack_specimen(const LabCase& c) {
  SpecimenPacking p;
  p.options = assembly_options(c.specimen);
  const auto t0 = Clock::now();
  if (c.specimen.shape == SpecimenShape::packing) {
    p.packing = read_packing_csv(c.specimen.file);
    if (static_cast<double>(p.packing.size()) > c.specimen.max_particles)
      throw InputError(fmt::format("{}: the packing holds {} spheres, above specimen.max_particles = {:.3g}: raise the "
                                   "limit (about 1 kB of memory per DE)",
                                   c.specimen.file, p.packing.size(), c.specimen.max_particles));
    p.seconds.emplace_back("read_packing", seconds_since(t0));
  } else {
    MeshedPacking m = pack_meshed_specimen(c.specimen, p.seconds);
    p.packing = std::move(m.packing);
    p.options.specimen_volume = m.volume;
    p.options.surface_distance = std::move(m.surface_distance);
    p.packing_stages = std::move(m.stats.stages);
  }
  return p;
}

SpecimenBuild assemble_specimen(const SpecimenPacking& p) {
  SpecimenBuild b;
  b.seconds = p.seconds;
  b.packing_stages = p.packing_stages;
  const auto t0 = Clock::now();
  b.assembly = assemble(p.packing, p.options);
  b.seconds.emplace_back("assembly", seconds_since(t0));
  return b;
}

SpecimenBuild build_specimen(const LabCase& c) { return assemble_specimen(pack_specimen(c)); }

}  // namespace cdem
