// The specimen of a case: its packing (read or generated) through the assembly.
#pragma once
#include "assembly/assembly.hpp"
#include "io/case.hpp"

namespace cdem {

AssemblyOptions assembly_options(const SpecimenConfig& specimen);

// Throws InputError for a shape this build cannot make.
Assembly specimen_assembly(const Case& c);

}  // namespace cdem
