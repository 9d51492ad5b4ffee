// Compiled (syntax only) by the StageBoundaries tests of CMakeLists.txt: with the solver stage's
// include folder it compiles; with the laws stage's, which comes before the solver, it must not.
#include "solver/particles.hpp"

int main() { return static_cast<int>(cdem::Particles{}.size()); }
