// A specimen from a geometry: tetrahedral mesh (Gmsh), then the Jerier packing of that mesh.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "lab/test_config.hpp"
#include "packing/jerier.hpp"
#include "packing/sphere_packing.hpp"

namespace cdem {

struct MeshedPacking {
  SpherePacking packing;
  double volume = 0;               // of the domain packed (inside the true surface when there is one), m^3
  std::vector<double> surface_distance;  // m, from each centre to the (true) surface (infinity beyond 5 rmax)
  PackingStats stats;              // count, compactness and time after each stage
};

// Appends the wall time of each stage to `seconds`. Throws InputError for a bad geometry.
MeshedPacking pack_meshed_specimen(const SpecimenConfig& specimen, std::vector<std::pair<std::string, double>>& seconds);

}  // namespace cdem
