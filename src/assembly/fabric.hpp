// Fabric tensor of the link directions, F = (1/N) sum n (x) n: its eigenvalues are 1/3 each for an
// isotropic assembly (the check of the paper's Fig. 7).
#pragma once
#include <array>

#include "assembly/assembly.hpp"

namespace cdem {

std::array<double, 3> fabric_eigenvalues(const Assembly& assembly);  // sorted, ascending

}  // namespace cdem
