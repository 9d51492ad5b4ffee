// The specimen of a case: its packing (read from a file, or generated from a tetrahedral mesh of
// the geometry) through the assembly.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "assembly/assembly.hpp"
#include "io/case.hpp"
#include "packing/jerier.hpp"

namespace cdem {

struct SpecimenBuild {
  Assembly assembly;
  std::vector<std::pair<std::string, double>> seconds;  // wall time of each stage, in order
  std::vector<PackingStage> packing_stages;             // generated packings only
};

AssemblyOptions assembly_options(const SpecimenConfig& specimen);

// Throws InputError for bad geometry or packing input.
SpecimenBuild build_specimen(const Case& c);

}  // namespace cdem
