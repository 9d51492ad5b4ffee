// The specimen of a case: its packing (read from a file, or generated from a tetrahedral mesh of
// the geometry) through the assembly.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "assembly/assembly.hpp"
#include "lab/test_config.hpp"
#include "packing/jerier.hpp"

namespace cdem {

struct SpecimenBuild {
  Assembly assembly;
  std::vector<std::pair<std::string, double>> seconds;  // wall time of each stage, in order
  std::vector<PackingStage> packing_stages;             // generated packings only
};

AssemblyOptions assembly_options(const SpecimenConfig& specimen);

// The packing of a case before any material enters: what a calibration builds once and links again
// for each set of parameters.
struct SpecimenPacking {
  SpherePacking packing;
  AssemblyOptions options;                              // with the mesh's volume and surface distances
  std::vector<std::pair<std::string, double>> seconds;  // wall time of each stage, in order
  std::vector<PackingStage> packing_stages;
};

// Throws InputError for bad geometry or packing input.
SpecimenPacking pack_specimen(const LabCase& c);
SpecimenBuild assemble_specimen(const SpecimenPacking& packing);
SpecimenBuild build_specimen(const LabCase& c);  // pack_specimen, then assemble_specimen

}  // namespace cdem
