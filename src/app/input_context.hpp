// The later stages (mesher, packing, assembly) know the key that made their input bad, not the file
// or line it came from: their messages get that origin here, where the case file is known.
#pragma once
#include <string>
#include <vector>

#include "core/error.hpp"
#include "input/case.hpp"

namespace cdem {

// `message` with its origin in front: "file:line" (or "--set key") of the key it starts with
// ("specimen.coordination = 12: ..."), else the packing file for a message about the packing's
// spheres, else the case file. A message that already names where it comes from is unchanged.
std::string in_case_context(const Case& c, const std::vector<std::string>& overrides, const std::string& message);

template <class F>
auto with_case_context(const Case& c, const std::vector<std::string>& overrides, F&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const InputError& e) {
    throw InputError(in_case_context(c, overrides, e.what()));
  }
}

}  // namespace cdem
