// Packing files: a header line naming the columns x,y,z,r (m), then one sphere per line.
#pragma once
#include <string>

#include "packing/sphere_packing.hpp"

namespace cdem {

// Throws InputError naming the file and the line of the first bad row.
SpherePacking read_packing_csv(const std::string& path);
std::string packing_csv(const SpherePacking& packing);

}  // namespace cdem
