#include "lab/specimen.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/packing_csv.hpp"

namespace cdem {

AssemblyOptions assembly_options(const SpecimenConfig& s) {
  AssemblyOptions o;
  o.coordination = s.coordination;
  o.platen_thickness = s.platen_thickness;
  return o;
}

Assembly specimen_assembly(const Case& c) {
  if (c.specimen.shape != "packing")
    throw InputError(fmt::format("{}: specimen.shape: '{}' needs the mesh packer, which this build does not have; "
                                 "use shape: packing with a file of x,y,z,r",
                                 c.file, c.specimen.shape));
  return assemble(read_packing_csv(c.specimen.file), c.material, assembly_options(c.specimen));
}

}  // namespace cdem
