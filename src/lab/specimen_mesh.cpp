#include "lab/specimen_mesh.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace cdem {

MeshedPacking pack_meshed_specimen(const SpecimenConfig& s, std::vector<std::pair<std::string, double>>&) {
  throw InputError(fmt::format("specimen.shape: '{}' needs the mesh packer, which this build does not have yet; "
                               "use shape: packing with a file of x,y,z,r", s.shape));
}

}  // namespace cdem
