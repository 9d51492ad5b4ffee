// Compiled (syntax only) by the StageBoundaries tests of CMakeLists.txt: with the input stage's
// include folder it compiles; with the lab stage's, which comes before input, it must not.
#include "input/case.hpp"

int main() { return static_cast<int>(cdem::Case{}.file.size()); }
