// The two ways a command fails (docs/design.md "Exit status"): bad input (exit 2) or a failed run (exit 1).
#pragma once
#include <stdexcept>
#include <string>

namespace cdem {

// The input is wrong: the message names the file, the key (or line) and what was expected.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The input was valid but the run could not go on (an unstable time step, a NaN, an I/O failure).
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace cdem
