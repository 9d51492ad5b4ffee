// The `material:` section, the same in a case file and a law file (docs/design.md "Case file").
#pragma once
#include "input/yaml_schema.hpp"
#include "laws/material.hpp"

namespace cdem {

// Reads and checks the section (missing keys keep Material's defaults; micro_macro, when not
// given in full, takes the rest from paper_micro_macro(mtl.enabled)). Fails on unknown keys.
Material read_material(yaml::Map section);

}  // namespace cdem
