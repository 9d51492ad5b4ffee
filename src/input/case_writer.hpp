// Writing a case back: the case file as parsed (with its --set overrides applied), its material
// section replaced, its file paths made absolute, so that the written case runs from any folder
// and gives what its material says (`cdem calibrate` writes DIR/calibrated.yaml with it).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "laws/material.hpp"

namespace cdem {

// `tests`: the test.type written (e.g. elastic, compression, tension); `header`: comment lines.
// The numbers are written with 17 significant digits, so that reading them back gives the same bits.
std::string case_with_material(const std::string& case_file, const std::vector<std::string>& overrides,
                               const Material& material, const std::vector<std::string>& tests,
                               const std::string& header);

}  // namespace cdem
